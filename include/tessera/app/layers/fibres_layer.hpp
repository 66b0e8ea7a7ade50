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
  FibreMode mode = FibreMode::streamlines;          // hyperstreamline tubelets or lines
  FibreColoring coloring = FibreColoring::direction;  // |e1| as RGB, or Westin cl/cp/cs
  float line_width_px = 2.0f;                       // streamlines: width on screen
};

inline const FieldTable<FibresSettings> fibres_fields{"fibres", "Fibre tracks: hyperstreamlines or streamlines (thesis §3.7)", {
    choice_field<&FibresSettings::mode>("mode", choices<FibreMode, 2, to_string>(), "tubelets (hyperstreamlines) or plain streamlines"),
    choice_field<&FibresSettings::coloring>("coloring", choices<FibreColoring, 2, to_string>(), "principal direction as RGB, or Westin linear/planar/spherical"),
    field<&FibresSettings::line_width_px>("line_width", range(0.5, 20.0), "px", "streamline width"),
}};

/// Westin's colour: linear green, planar yellow, spherical red, blended by cl, cp, cs.
Rgba westin_color(double cl, double cp, double cs);
/// |d| as RGB (x red, y green, z blue), the DTI convention.
Rgba direction_color(double dx, double dy, double dz);

class FibresLayer final : public Layer {
 public:
  explicit FibresLayer(DtiDocument& doc) : Layer("fibres"), doc_(doc) {}
  std::string label() const override;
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
};

}  // namespace tessera::app
