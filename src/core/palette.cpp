#include "tessera/core/palette.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace tessera {

Rgba categorical_color(std::size_t i) {
  // Tableau-20 order: saturated hues first, their light partners after.
  static constexpr std::array<Rgba, 20> k = {
      pack_rgba(31, 119, 180),  pack_rgba(255, 127, 14),  pack_rgba(44, 160, 44),   pack_rgba(214, 39, 40),
      pack_rgba(148, 103, 189), pack_rgba(140, 86, 75),   pack_rgba(227, 119, 194), pack_rgba(127, 127, 127),
      pack_rgba(188, 189, 34),  pack_rgba(23, 190, 207),  pack_rgba(174, 199, 232), pack_rgba(255, 187, 120),
      pack_rgba(152, 223, 138), pack_rgba(255, 152, 150), pack_rgba(197, 176, 213), pack_rgba(196, 156, 148),
      pack_rgba(247, 182, 210), pack_rgba(199, 199, 199), pack_rgba(219, 219, 141), pack_rgba(158, 218, 229)};
  return k[i % k.size()];
}

namespace {

Rgba lerp_table(const float (*table)[3], int n, double t) {
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * (n - 1);
  int i = std::min(int(t), n - 2);
  float f = float(t - i);
  auto ch = [&](int c) { return table[i][c] * (1 - f) + table[i + 1][c] * f; };
  return pack_rgbaf(ch(0), ch(1), ch(2));
}

// Viridis sampled at 9 points (matplotlib's perceptually uniform map).
constexpr float kViridis[9][3] = {{0.267f, 0.005f, 0.329f}, {0.283f, 0.141f, 0.458f}, {0.254f, 0.265f, 0.530f},
                                  {0.207f, 0.372f, 0.553f}, {0.164f, 0.471f, 0.558f}, {0.128f, 0.567f, 0.551f},
                                  {0.135f, 0.659f, 0.518f}, {0.478f, 0.821f, 0.318f}, {0.993f, 0.906f, 0.144f}};
constexpr float kBwr[3][3] = {{0.23f, 0.30f, 0.75f}, {0.87f, 0.87f, 0.87f}, {0.71f, 0.02f, 0.15f}};
constexpr float kRainbow[5][3] = {{0.0f, 0.0f, 1.0f}, {0.0f, 1.0f, 1.0f}, {0.0f, 1.0f, 0.0f}, {1.0f, 1.0f, 0.0f}, {1.0f, 0.0f, 0.0f}};

}  // namespace

Rgba ramp_color(Ramp ramp, double t) {
  switch (ramp) {
    case Ramp::viridis: return lerp_table(kViridis, 9, t);
    case Ramp::blue_white_red: return lerp_table(kBwr, 3, t);
    case Ramp::rainbow: return lerp_table(kRainbow, 5, t);
  }
  return pack_rgba(255, 0, 255);
}

}  // namespace tessera
