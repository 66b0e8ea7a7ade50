#pragma once
// The part as it was before the last remesh (Repair > Remeshing), as a wireframe over the new
// mesh: before and after in one view, toggled from the layer tree. A snapshot of the old
// elements' edges taken when the remesh is applied; the remesh's undo entry switches what the
// layer shows with the model (app::replace_part_by_remesh), so after an undo it shows the part
// before the remesh still applied, or nothing and says so. Not saved in the session (after a load
// the label says there is nothing to show until the next remesh).
#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "tessera/app/layer.hpp"
#include "tessera/core/color.hpp"
#include "tessera/fe/model/model.hpp"

namespace tessera::app {

class MeshDocument;

/// The edges of a part before a remesh, each once, in the layer's colour.
struct RemeshBefore {
  LineData lines;
  std::int64_t part_id = 0;  // PID of the remeshed part
};

/// What a RemeshBeforeLayer shows. Shared: undo entries hold it weakly and switch it, so removing
/// the layer makes them leave it alone.
struct RemeshBeforeState {
  std::shared_ptr<const RemeshBefore> shown;   // null: nothing drawn
  std::shared_ptr<const RemeshBefore> undone;  // while nothing is shown: the remesh just undone (the label names it)
  std::uint64_t revision = 0;                  // moves with every change of the two
  void show(std::shared_ptr<const RemeshBefore> before, std::shared_ptr<const RemeshBefore> undone_one = nullptr);
};

class RemeshBeforeLayer final : public Layer {
 public:
  static constexpr Rgba edge_color = pack_rgba(230, 60, 160);
  static constexpr float edge_width_px = 1.5f;

  explicit RemeshBeforeLayer(MeshDocument&) : Layer("remesh_before"), state_(std::make_shared<RemeshBeforeState>()) {}
  std::string label() const override;
  nlohmann::json settings() const override { return nlohmann::json::object(); }
  void apply_settings(const nlohmann::json&) override {}

  /// The edges of `shells` of `model` (the part before the remesh, each edge once).
  static std::shared_ptr<const RemeshBefore> snapshot(const fe::FeModel& model, std::span<const std::int32_t> shells, std::int64_t part_id);
  /// Shows snapshot(model, shells, part_id).
  void set_part(const fe::FeModel& model, std::span<const std::int32_t> shells, std::int64_t part_id);
  const std::shared_ptr<RemeshBeforeState>& state() { return state_; }
  /// The part shown, or null.
  const RemeshBefore* shown() const { return state_->shown.get(); }
  std::size_t edge_count() const { return state_->shown ? state_->shown->lines.segment_count() : 0; }

 protected:
  std::uint64_t source_revision() const override { return state_->revision; }
  void build(LayerBatches& out) override;

 private:
  std::shared_ptr<RemeshBeforeState> state_;
};

}  // namespace tessera::app
