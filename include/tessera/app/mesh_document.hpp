#pragma once
// An FE model or surface mesh and its layers (surface, quality colours, Fig. 2.11 diagonals,
// boundary and T-joint edges). Derived data (quality, topology, the drawn geometry, the picking
// BVH) is computed when first requested and kept until the revision it came from moves.
#include <array>
#include <memory>

#include "tessera/app/cached.hpp"
#include "tessera/app/document.hpp"
#include "tessera/app/layer.hpp"
#include "tessera/core/params.hpp"
#include "tessera/core/triangle_bvh.hpp"
#include "tessera/fe/mesh/geometry.hpp"
#include "tessera/fe/model/model.hpp"
#include "tessera/fe/quality/quality_analysis.hpp"
#include "tessera/fe/quality/quality_colors.hpp"
#include "tessera/fe/topology/topology.hpp"
#include "tessera/io/fe/fe_io.hpp"

namespace tessera::app {

class SurfaceLayer;
class QualityLayer;

/// Which parts are drawn. Every layer, Fit and box selection respect it.
struct PartFilter {
  std::vector<std::int64_t> hidden;    // part ids (PIDs) not drawn
  std::vector<std::int64_t> isolated;  // when non-empty, only these part ids are drawn
};

inline const FieldTable<PartFilter> part_filter_fields{
    "part_filter", "Parts a mesh document shows (keys of its session entry)", {
    field<&PartFilter::hidden>("hidden_parts", "", "part ids (PIDs) not drawn"),
    field<&PartFilter::isolated>("isolated_parts", "", "when not empty, only these part ids are drawn"),
}};

class MeshDocument final : public Document {
 public:
  /// With the default layers: surface, quality colours (hidden), warp diagonals, boundary and
  /// T-joint edges (hidden).
  explicit MeshDocument(std::shared_ptr<fe::FeModel> model);
  ~MeshDocument() override;
  const char* kind() const override { return "mesh"; }
  /// Of the shown parts (Fit frames what is shown); the whole model when every part is hidden.
  Bounds bounds() const override;
  nlohmann::json settings() const override;
  void apply_settings(const nlohmann::json& s) override;
  std::string summary() const override;

  const fe::FeModel& model() const { return *model_; }
  std::shared_ptr<fe::FeModel> model_ptr() { return model_; }
  /// Edits since the last load or save (the model's revision moved).
  bool modified() const { return model_->revision() != saved_revision_; }
  /// Writes the model (format by extension; the deck's own format keeps untouched cards and
  /// INCLUDEd files) and makes `target` the document's path. Throws tessera::Error.
  io::FeWriteResult save(const std::filesystem::path& target);

  // ---- layers ----
  LayerStack& layers() override { return layers_; }
  SurfaceLayer& surface();              // the first surface layer (added back when removed)
  QualityLayer& quality_colors();       // the quality colour layer (added back, hidden, when removed)
  /// Element colours as drawn (one per shell): the visible quality layer's, else the surface's.
  std::vector<Rgba> element_colors();

  // ---- view state ----
  const PartFilter& parts() const { return parts_; }
  void set_parts(PartFilter parts);
  /// False for a part hidden directly or by an isolation of other parts.
  bool part_shown(std::int64_t part_id) const;
  const fe::QualityProfile& quality_profile() const { return profile_; }
  void set_quality_profile(const fe::QualityProfile& profile);

  /// Moves with every model edit and every change of parts, profile or selection; layers key
  /// their batches on it.
  std::uint64_t revision() const;
  /// Model-space origin of the render batches (float precision far from 0).
  glm::dvec3 origin() const;

  // ---- derived data, computed on request ----
  const fe::QualityAnalysis& require_quality() const;     // under quality_profile()
  const fe::TopologyResult& require_topology() const;     // whole model, no loops
  const std::vector<std::uint8_t>& require_shown_shells() const;
  const fe::MeshGeometry& require_geometry() const;       // shown shells, relative to origin()
  const TriangleBvh& require_bvh() const;                 // over require_geometry().triangles
  struct CacheCounts { std::size_t quality = 0, topology = 0, geometry = 0, bvh = 0; };
  CacheCounts cache_counts() const;  // how often each was computed (tests)

  // ---- selection (app/picking does the picking) ----
  /// Once elements or nodes were added or removed since it was made (a remesh, a fill, their
  /// undo), its elements and nodes go, since their indices then name other entities or none; the
  /// parts they belonged to stay selected (while the parts are the same), so the part a remesh
  /// replaced is still the one the panels act on.
  const fe::EntitySet& selection() const;
  void set_selection(fe::EntitySet selection);
  void clear_selection();

 private:
  using Rev2 = std::pair<std::uint64_t, std::uint64_t>;
  std::shared_ptr<fe::FeModel> model_;
  std::uint64_t saved_revision_ = 0;
  PartFilter parts_;
  fe::QualityProfile profile_ = fe::QualityProfile::thesis();
  std::uint64_t parts_revision_ = 0, profile_revision_ = 0;
  mutable std::uint64_t selection_revision_ = 0;
  mutable fe::EntitySet selection_{"selection", {}, {}, {}};
  // The model's counts the selection's indices refer to.
  mutable std::array<std::size_t, 3> selection_counts_{0, 0, 0};
  std::vector<std::int32_t> selection_parts_;  // of its elements and parts, when it was made
  std::array<std::size_t, 3> model_counts() const;
  LayerStack layers_;
  mutable Cached<fe::QualityAnalysis, Rev2> quality_;
  mutable Cached<fe::TopologyResult, std::uint64_t> topology_;
  mutable Cached<std::vector<std::uint8_t>, Rev2> shown_;
  mutable Cached<fe::MeshGeometry, Rev2> geometry_;
  mutable Cached<std::unique_ptr<TriangleBvh>, Rev2> bvh_;
  mutable Cached<Bounds, std::uint64_t> model_bounds_;
  mutable Cached<Bounds, Rev2> shown_bounds_;
  Rev2 view_key() const { return {model_->revision(), parts_revision_}; }
};

}  // namespace tessera::app
