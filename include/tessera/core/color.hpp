#pragma once
// Colours travel as packed 8-bit RGBA in one uint32 with red in the lowest byte, so a buffer of
// them uploads to GL as GL_UNSIGNED_BYTE x4 normalised, in r,g,b,a order on little-endian hosts.
#include <cstdint>

namespace tessera {

using Rgba = std::uint32_t;

constexpr Rgba pack_rgba(std::uint8_t r, std::uint8_t g, std::uint8_t b, std::uint8_t a = 255) {
  return Rgba(r) | (Rgba(g) << 8) | (Rgba(b) << 16) | (Rgba(a) << 24);
}
constexpr Rgba pack_rgbaf(float r, float g, float b, float a = 1.0f) {
  auto q = [](float v) { return std::uint8_t(v <= 0 ? 0 : v >= 1 ? 255 : int(v * 255.0f + 0.5f)); };
  return pack_rgba(q(r), q(g), q(b), q(a));
}
constexpr std::uint8_t red(Rgba c) { return std::uint8_t(c & 0xff); }
constexpr std::uint8_t green(Rgba c) { return std::uint8_t((c >> 8) & 0xff); }
constexpr std::uint8_t blue(Rgba c) { return std::uint8_t((c >> 16) & 0xff); }
constexpr std::uint8_t alpha(Rgba c) { return std::uint8_t(c >> 24); }

}  // namespace tessera
