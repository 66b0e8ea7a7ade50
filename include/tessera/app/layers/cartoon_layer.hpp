#pragma once
// The cartoon of a molecule (mol::build_cartoon, thesis §3.3.2) as one mesh batch with a colour
// per vertex, taken from its residue. Built on the positions drawn now, so it follows the
// trajectory: the cartoon topology once per molecule, then per frame build_cartoon_into on the
// same result (its storage kept). The geometry is built again only when the frame or the
// geometry settings move (a new colour only recolours). With recompute_per_frame the secondary structure is DSSP on each
// frame, kept for the last frames in an LRU; otherwise the structure's (file, or DSSP of the
// first frame when the file has none).
#include <optional>
#include <string>
#include <vector>

#include "tessera/app/cartoon_representation.hpp"
#include "tessera/app/frame_lru.hpp"
#include "tessera/app/layer.hpp"
#include "tessera/core/status.hpp"
#include "tessera/mol/cartoon/cartoon.hpp"

namespace tessera::app {

class MoleculeDocument;

/// What the last build made (CartoonResult without its geometry), for the panel and tests.
struct CartoonStats {
  int pieces = 0, chain_breaks = 0, flips_corrected = 0, residues_drawn = 0, residues_skipped = 0;
  std::size_t triangle_count = 0;
  std::size_t geometry_builds = 0;  // build_cartoon calls so far
  double build_ms = 0;              // the last build_cartoon call, wall clock
  Status status;
};

class CartoonLayer final : public Layer {
 public:
  explicit CartoonLayer(MoleculeDocument& doc);
  std::string label() const override;
  /// The keys of cartoon_representation_fields and mol::cartoon_fields, flat in one entry.
  nlohmann::json settings() const override;
  void apply_settings(const nlohmann::json& s) override;
  /// Edit in place, then touch().
  CartoonRepresentation& representation() { return rep_; }
  const CartoonRepresentation& representation() const { return rep_; }
  mol::CartoonParams& params() { return params_; }
  const mol::CartoonParams& params() const { return params_; }

  const CartoonStats& stats() const { return stats_; }
  /// The atoms of protein and nucleic residues (what the view frames when the cartoon is shown).
  const std::vector<std::uint32_t>& atoms() const;
  /// Secondary structure used for the frame shown now, one per residue.
  std::span<const mol::SecondaryStructure> secondary_structure();
  const FrameLru<std::vector<mol::SecondaryStructure>>& secondary_structure_cache() const { return ss_cache_; }

 protected:
  std::uint64_t source_revision() const override;
  void build(LayerBatches& out) override;

 private:
  void build_geometry();
  MoleculeDocument& doc_;
  CartoonRepresentation rep_;
  mol::CartoonParams params_;
  FrameLru<std::vector<mol::SecondaryStructure>> ss_cache_{16};
  std::uint64_t ss_context_ = 0;      // trajectory and make-whole the cache was filled for
  std::optional<mol::CartoonTopology> topology_;  // once per molecule: a frame costs only the geometry
  mol::CartoonResult result_;         // of the key below; recolouring reuses it, a new frame its storage
  std::uint64_t geometry_positions_ = ~0ull;
  std::string geometry_settings_;
  CartoonStats stats_;
};

}  // namespace tessera::app
