#pragma once
// Colour ramps for per-element metric values: value + range -> packed RGBA (core/color.hpp), plus
// legend data (nicely rounded ticks). Ramps are perceptual: viridis (sequential, matplotlib's,
// sampled at 17 points) and cool-warm (Moreland's diverging blue-white-red, 9 points), linearly
// interpolated in sRGB. Mapping goes through a 256-entry table so a 100k-element recolour is a
// fraction of a frame.
#include <span>
#include <string>
#include <vector>

#include "tessera/core/color.hpp"
#include "tessera/fe/quality/quality_metrics.hpp"

namespace tessera::fe {

enum class ColorRamp { viridis, cool_warm };

const char* to_string(ColorRamp ramp);

/// Colour at t in [0,1] (clamped) along the ramp.
Rgba ramp_color(ColorRamp ramp, double t);

struct QualityColorParams {
  ColorRamp ramp = ColorRamp::viridis;
  double lo = 0.0, hi = 1.0;          // value range mapped onto the ramp (clamped outside); lo > hi flips it
  Rgba not_applicable = pack_rgba(128, 128, 128);  // NaN values (skew/taper of triangles)
  const std::uint16_t* hard_fail = nullptr;       // optional per-element flags (QualityField::hard_fail)...
  std::uint16_t fail_mask = 0;                     // ...elements with (flags & fail_mask) != 0 get fail_color
  Rgba fail_color = pack_rgba(228, 26, 28);
};

/// Range and direction per metric so the good end is always the bright end of viridis
/// (e.g. warping 45 -> 0 deg, min angle 0 -> 90 deg, distortion 0 -> 1).
QualityColorParams default_color_params(Metric metric);

/// Writes one colour per value into out (out.size() >= values.size()).
void quality_colors(std::span<const double> values, const QualityColorParams& params, std::span<Rgba> out);
std::vector<Rgba> quality_colors(std::span<const double> values, const QualityColorParams& params);

struct LegendTick {
  double value = 0;   // metric value at the tick
  double position = 0;  // 0..1 along the ramp (0 = params.lo end)
  Rgba color = 0;
  std::string label;  // value formatted with the precision the tick step needs
};

struct Legend {
  ColorRamp ramp = ColorRamp::viridis;
  double lo = 0, hi = 1;
  std::string title;  // metric name and unit
  std::vector<LegendTick> ticks;  // "nice" steps (1, 2, 5 x 10^k) inside [min(lo,hi), max(lo,hi)]
};

Legend make_legend(const QualityColorParams& params, const std::string& title, int max_ticks = 6);

}  // namespace tessera::fe
