#pragma once
// The tracks of a DtiDocument: hyperstreamlines (tubelets with elliptical cross-sections from the
// two minor eigenvalues, thesis §3.7.3) or plain streamlines for comparison, coloured by
// principal direction (RGB) or by Westin's measures (linear green, planar yellow, isotropic red).
#include "tessera/app/layer.hpp"
#include "tessera/core/params.hpp"

namespace tessera::app {

class DtiDocument;

enum class FibreMode { tubelets, streamlines };
enum class FibreColoring { direction, westin };
const char* to_string(FibreMode m);
const char* to_string(FibreColoring c);

struct FibresSettings {
  FibreMode mode = FibreMode::tubelets;             // hyperstreamline tubelets or lines
  FibreColoring coloring = FibreColoring::direction;  // |e1| as RGB, or Westin cl/cp/cs
  double radius_scale = 0.5;                        // mm: semi-axis of the largest eigenvalue (sqrt mapping, docs/tubelets.md)
  float line_width_px = 2.0f;                       // streamlines: width on screen
};

inline const FieldTable<FibresSettings> fibres_fields{"fibres", "Fibre tracks: hyperstreamlines or streamlines (thesis §3.7)", {
    choice_field<&FibresSettings::mode>("mode", choices<FibreMode, 2, to_string>(), "tubelets (hyperstreamlines) or plain streamlines"),
    choice_field<&FibresSettings::coloring>("coloring", choices<FibreColoring, 2, to_string>(), "principal direction as RGB, or Westin linear/planar/spherical"),
    field<&FibresSettings::radius_scale>("radius_scale", range(0.01, 100.0), "mm", "tubelet semi-axis for the largest eigenvalue (sqrt mapping)"),
    field<&FibresSettings::line_width_px>("line_width", range(0.5, 20.0), "px", "streamline width"),
}};

class FibresLayer final : public Layer {
 public:
  explicit FibresLayer(DtiDocument& doc) : Layer("fibres"), doc_(doc) {}
  std::string label() const override;
  /// Tubelets drawn by the last build (0 in streamline mode).
  std::size_t tubelet_count() const { return tubelets_; }
  nlohmann::json settings() const override;
  void apply_settings(const nlohmann::json& s) override;
  FibresSettings& edit() { touch(); return settings_; }
  const FibresSettings& get() const { return settings_; }

 protected:
  std::uint64_t source_revision() const override;
  void build(LayerBatches& out) override;

 private:
  DtiDocument& doc_;
  FibresSettings settings_;
  std::size_t tubelets_ = 0;
};

}  // namespace tessera::app
