#pragma once
// The part as it was before the last remesh (Repair > Remeshing), as a wireframe over the new
// mesh: before and after in one view, toggled from the layer tree. A snapshot of the old
// elements' edges taken when the remesh is applied; not saved in the session (after a load the
// label says there is nothing to show until the next remesh).
#include <cstdint>
#include <span>
#include <string>

#include "tessera/app/layer.hpp"
#include "tessera/core/color.hpp"
#include "tessera/fe/model/model.hpp"

namespace tessera::app {

class MeshDocument;

class RemeshBeforeLayer final : public Layer {
 public:
  static constexpr Rgba edge_color = pack_rgba(230, 60, 160);
  static constexpr float edge_width_px = 1.5f;

  explicit RemeshBeforeLayer(MeshDocument&) : Layer("remesh_before") {}
  std::string label() const override;
  nlohmann::json settings() const override { return nlohmann::json::object(); }
  void apply_settings(const nlohmann::json&) override {}

  /// Takes the edges of `shells` of `model` (the part before the remesh, each edge once).
  void set_part(const fe::FeModel& model, std::span<const std::int32_t> shells, std::int64_t part_id);
  std::size_t edge_count() const { return lines_.segment_count(); }

 protected:
  std::uint64_t source_revision() const override { return revision_; }
  void build(LayerBatches& out) override;

 private:
  LineData lines_;
  std::int64_t part_id_ = 0;
  std::uint64_t revision_ = 0;
};

}  // namespace tessera::app
