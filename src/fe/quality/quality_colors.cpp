#include "tessera/fe/quality/quality_colors.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace tessera::fe {
namespace {

using Rgb = std::array<float, 3>;

// matplotlib's viridis (CC0) at t = i/16.
constexpr Rgb viridis[] = {
    {0.2670f, 0.0049f, 0.3294f}, {0.2823f, 0.0950f, 0.4173f}, {0.2788f, 0.1755f, 0.4834f},
    {0.2590f, 0.2515f, 0.5247f}, {0.2297f, 0.3224f, 0.5457f}, {0.1994f, 0.3876f, 0.5546f},
    {0.1727f, 0.4488f, 0.5579f}, {0.1490f, 0.5081f, 0.5573f}, {0.1276f, 0.5669f, 0.5506f},
    {0.1206f, 0.6258f, 0.5335f}, {0.1579f, 0.6838f, 0.5017f}, {0.2461f, 0.7389f, 0.4520f},
    {0.3692f, 0.7889f, 0.3829f}, {0.5160f, 0.8312f, 0.2943f}, {0.6785f, 0.8637f, 0.1895f},
    {0.8456f, 0.8873f, 0.0997f}, {0.9932f, 0.9062f, 0.1439f}};
// Moreland's cool-warm diverging map at t = i/8.
constexpr Rgb cool_warm[] = {{0.2298f, 0.2987f, 0.7537f}, {0.3837f, 0.5102f, 0.9178f}, {0.5543f, 0.6901f, 0.9955f},
                             {0.7240f, 0.8149f, 0.9757f}, {0.8674f, 0.8644f, 0.8626f}, {0.9595f, 0.7670f, 0.6741f},
                             {0.9567f, 0.5980f, 0.4773f}, {0.8654f, 0.3711f, 0.2958f}, {0.7057f, 0.0156f, 0.1502f}};

template <std::size_t N>
Rgba sample(const Rgb (&table)[N], double t) {
  t = std::clamp(std::isnan(t) ? 0.0 : t, 0.0, 1.0) * double(N - 1);
  const std::size_t i = std::min(std::size_t(t), N - 2);
  const float f = float(t - double(i));
  const Rgb& a = table[i];
  const Rgb& b = table[i + 1];
  return pack_rgbaf(a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2]));
}

std::string format_tick(double v, double step) {
  const int decimals = std::max(0, int(std::ceil(-std::log10(step) - 1e-9)));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v == 0 ? 0.0 : v);
  return buf;
}

}  // namespace

const char* to_string(ColorRamp ramp) { return ramp == ColorRamp::viridis ? "viridis" : "cool_warm"; }

Rgba ramp_color(ColorRamp ramp, double t) {
  return ramp == ColorRamp::viridis ? sample(viridis, t) : sample(cool_warm, t);
}

QualityColorParams default_color_params(Metric m) {
  QualityColorParams p;
  switch (m) {
    case Metric::distortion:
    case Metric::aspect: p.lo = 0.0, p.hi = 1.0; break;
    case Metric::edge_ratio: p.lo = 4.0, p.hi = 1.0; break;
    case Metric::min_angle: p.lo = 0.0, p.hi = 90.0; break;
    case Metric::max_angle: p.lo = 180.0, p.hi = 90.0; break;
    case Metric::warping: p.lo = 45.0, p.hi = 0.0; break;
    case Metric::skew: p.lo = 1.0, p.hi = 0.0; break;
    case Metric::taper: p.lo = 1.0, p.hi = 0.0; break;
    case Metric::scaled_jacobian: p.lo = 0.0, p.hi = 1.0; break;
  }
  return p;
}

void quality_colors(std::span<const double> values, const QualityColorParams& p, std::span<Rgba> out) {
  std::array<Rgba, 256> lut;
  for (int i = 0; i < 256; ++i) lut[i] = ramp_color(p.ramp, i / 255.0);
  const double span = p.hi - p.lo;
  const double scale = span != 0 ? 255.0 / span : 0.0;
  const std::size_t n = std::min(values.size(), out.size());
  for (std::size_t i = 0; i < n; ++i) {
    const double v = values[i];
    if (p.hard_fail && (p.hard_fail[i] & p.fail_mask)) {
      out[i] = p.fail_color;
    } else if (std::isnan(v)) {
      out[i] = p.not_applicable;
    } else {
      const double t = std::clamp((v - p.lo) * scale, 0.0, 255.0);  // also clamps +-inf
      out[i] = lut[int(t + 0.5)];
    }
  }
}

std::vector<Rgba> quality_colors(std::span<const double> values, const QualityColorParams& params) {
  std::vector<Rgba> out(values.size());
  quality_colors(values, params, out);
  return out;
}

Legend make_legend(const QualityColorParams& p, const std::string& title, int max_ticks) {
  Legend l;
  l.ramp = p.ramp;
  l.lo = p.lo;
  l.hi = p.hi;
  l.title = title;
  const double a = std::min(p.lo, p.hi), b = std::max(p.lo, p.hi);
  if (!(b > a) || max_ticks < 2) {
    l.ticks.push_back({p.lo, 0.0, ramp_color(p.ramp, 0.0), format_tick(p.lo, 1.0)});
    return l;
  }
  const double raw = (b - a) / double(max_ticks - 1);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10 * mag;
  for (double m : {1.0, 2.0, 5.0})
    if (m * mag >= raw * (1 - 1e-9)) {
      step = m * mag;
      break;
    }
  for (double v = std::ceil(a / step - 1e-9) * step; v <= b + step * 1e-9; v += step) {
    const double pos = (v - p.lo) / (p.hi - p.lo);
    l.ticks.push_back({v, pos, ramp_color(p.ramp, pos), format_tick(v, step)});
  }
  return l;
}

}  // namespace tessera::fe
