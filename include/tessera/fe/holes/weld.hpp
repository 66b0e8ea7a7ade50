#pragma once
// Welding coincident nodes (thesis §2.4.2: independently meshed parts often have nodes on top of
// each other that no element shares, so their common border counts as boundary twice over): each
// node within `tolerance` of another is replaced in every shell by the smallest-index node of its
// cluster. Run before hole detection when the parts should be joined; in the window it is one
// undoable edit.
#include <array>
#include <cstdint>
#include <vector>

#include "tessera/core/params.hpp"
#include "tessera/core/status.hpp"
#include "tessera/fe/model/model.hpp"

namespace tessera::fe {

struct WeldParams {
  double tolerance = 1e-4;  // nodes closer than this are one node, model units
};

inline const FieldTable<WeldParams> weld_fields{"weld", "Welding coincident nodes (thesis §2.4.2)", {
    field<&WeldParams::tolerance>("tolerance", at_least(0.0), "model units", "nodes closer than this become one node"),
}};

struct WeldResult {
  std::vector<std::array<std::int32_t, 2>> merged;  // (node, the node it becomes), node > kept
  int shells_changed = 0;    // by apply_weld
  int shells_kept = 0;       // shells left as they were: welding would have joined two of their corners
  Status status;
};

/// Finds the welds (the model is not changed).
WeldResult find_welds(const FeModel& model, const WeldParams& params = {});
/// Rewrites the shells' corners; fills shells_changed / shells_kept. The merged nodes stay, unused.
void apply_weld(FeModel& model, WeldResult& welds);
/// find_welds then apply_weld: what `--weld` and the Weld button do.
WeldResult weld_nodes(FeModel& model, const WeldParams& params = {});

}  // namespace tessera::fe
