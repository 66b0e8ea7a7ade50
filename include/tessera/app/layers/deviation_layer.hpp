#pragma once
// The deviation map (thesis Fig. 2.18) as a layer: the shown shells drawn over the surface with a
// per-node colour from the distance to a reference surface, viridis between the lower and upper
// limits, neutral grey at or below the lower one. The reference is the model as it was when the
// layer was added (the mesh as loaded when that was before the first edit; the label says which)
// or another loaded model, or a deck named by the session key "reference" (read and measured when
// the session loads, so `tessera render` draws the map). The distances come from a job (compute()
// off the UI thread, then set_result()); until the first result the layer draws nothing.
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "tessera/app/layer.hpp"
#include "tessera/core/color.hpp"
#include "tessera/fe/deviation/deviation.hpp"

namespace tessera::app {

class MeshDocument;

class DeviationLayer final : public Layer {
 public:
  /// Reference: the document's model as it is now ("as loaded" when it has no edits yet).
  explicit DeviationLayer(MeshDocument& doc);
  std::string label() const override;
  nlohmann::json settings() const override;  // the deviation table's keys (docs/parameters.md)
  void apply_settings(const nlohmann::json& s) override;

  fe::DeviationParams& params() { return params_; }
  const fe::DeviationParams& params() const { return params_; }
  /// Another surface as the reference (another loaded model); the BVH is built here, once.
  void set_reference(fe::TriangleSurface reference, std::string label);
  const std::string& reference_label() const { return reference_label_; }
  /// Reads the deck at `path` as the reference and measures the map at once (the session key
  /// "reference"); errors name the key and the file.
  void set_reference_file(const std::string& path);
  const std::string& reference_path() const { return reference_path_; }  // empty unless from a file

  /// The work of one map, for a job: the model's shells as they are now, the reference and the
  /// params, copied here on the UI thread, so the job reads nothing that an edit could change.
  std::function<fe::DeviationResult(Progress&)> prepare() const;
  fe::DeviationResult compute(Progress& progress = Progress::none()) const { return prepare()(progress); }
  void set_result(fe::DeviationResult result);
  const std::optional<fe::DeviationResult>& result() const { return result_; }
  /// True when the model moved since the result was computed (the panel offers to run again).
  bool stale() const;
  /// Colour of one distance under the limits in effect.
  Rgba color_of(double distance) const;
  static constexpr Rgba neutral = pack_rgba(200, 200, 205);

  int job = 0;  // the JobRunner id while a computation runs (the Repair panel's section)

 protected:
  std::uint64_t source_revision() const override;
  void build(LayerBatches& out) override;

 private:
  MeshDocument& doc_;
  fe::DeviationParams params_;
  std::shared_ptr<const fe::DeviationSolver> solver_;
  std::string reference_label_;
  std::string reference_path_;
  std::optional<fe::DeviationResult> result_;
  std::uint64_t result_model_revision_ = 0;
};

}  // namespace tessera::app
