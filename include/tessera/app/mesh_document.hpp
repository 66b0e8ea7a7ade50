#pragma once
// FE model or surface mesh in the viewport: shaded shells, element edges, colour by part.
#include <memory>

#include <optional>

#include "tessera/app/document.hpp"
#include "tessera/app/mesh_representation.hpp"
#include "tessera/core/triangle_bvh.hpp"
#include "tessera/fe/model/model.hpp"
#include "tessera/fe/quality/quality_analysis.hpp"
#include "tessera/fe/quality/quality_colors.hpp"
#include "tessera/fe/topology/topology.hpp"
#include "tessera/io/fe/fe_io.hpp"

namespace tessera::app {

struct MeshPick {
  std::int32_t shell = -1;      // element under the cursor
  std::int32_t node = -1;       // its corner nearest to the hit point
  glm::dvec3 point{0.0};        // hit point, world units
};

class MeshDocument final : public Document {
 public:
  explicit MeshDocument(std::shared_ptr<fe::FeModel> model);
  const char* kind() const override { return "mesh"; }
  Bounds bounds() const override { return model_->bounds(); }
  void draw(const render::Renderer& renderer, const render::FrameView& frame) override;
  void release_gpu() override;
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
  MeshRepresentation& representation() { return rep_; }
  void mark_dirty() { dirty_ = true; analysis_.reset(); topology_.reset(); bvh_.reset(); }  // model edit or representation change
  /// Colours only (metric, range, failing highlight): the cheap path, one buffer upload.
  void mark_colors_dirty() { colors_dirty_ = true; }

  /// Quality of every element under the current profile (computed on first use, cached).
  const fe::QualityAnalysis& quality();
  const fe::TopologyResult& topology();
  fe::QualityColorParams color_params() const;  // the metric ramp in effect
  /// Element colours as drawn (one per shell).
  std::vector<Rgba> element_colors();

  // ---- picking and selection (Embree ray casts; screen-space box and lasso) ----
  std::optional<MeshPick> pick(const glm::dvec3& origin, const glm::dvec3& direction);
  /// Selects nodes (or elements, by centroid) whose projection lies inside `polygon` (NDC, a
  /// rectangle is a 4-point polygon). `add` keeps the previous selection. `visible_only` skips
  /// what other drawn elements hide from the camera (an Embree ray per candidate) and what lies
  /// only in hidden parts. Returns how many.
  std::size_t select_in_polygon(std::span<const glm::dvec2> polygon, const glm::dmat4& view_proj, bool elements, bool add,
                                bool visible_only = false);
  const fe::EntitySet& selection() const { return selection_; }
  void clear_selection();

 private:
  void sync();         // rebuilds what an edit of the model (a new revision) made stale
  void triangulate();  // drawn triangles and their shells (hidden/isolated parts respected)
  void rebuild();
  void upload_colors();
  std::optional<fe::QualityAnalysis> analysis_;
  std::optional<fe::TopologyResult> topology_;
  std::vector<std::int32_t> tri_shell_;  // shell of each drawn triangle
  bool colors_dirty_ = true;
  std::unique_ptr<render::GpuLines> overlay_;  // boundary, T-joint and warp diagonal lines
  std::unique_ptr<TriangleBvh> bvh_;           // over the drawn triangles, built on first pick
  std::vector<std::uint32_t> drawn_tris_;
  fe::EntitySet selection_{"selection", {}, {}, {}};
  std::unique_ptr<render::GpuSpheres> selected_nodes_;
  float node_marker_radius_ = 1.0f;
  std::shared_ptr<fe::FeModel> model_;
  std::uint64_t built_revision_ = 0, saved_revision_ = 0;
  MeshRepresentation rep_;
  bool dirty_ = true;
  std::unique_ptr<render::GpuMesh> mesh_;
  std::unique_ptr<render::GpuLines> edges_;
};

}  // namespace tessera::app
