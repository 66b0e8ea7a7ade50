#pragma once
// A per-atom property felt through the surface (thesis §3.5.2 maps atom type and charge; the same
// idea takes any per-atom value: hydrophobicity, RMSF, B-factor). The value of the atom under the
// proxy is mapped linearly over [lo, hi] (clamped) to t in [0, 1], and gain × t acts on one
// channel:
//   friction         μ_s, μ_d += gain t        (absolute coefficient added)
//   stickiness       μ_s, μ_d *= 1 + gain t    (relative)
//   repulsion        force += gain t × normal, N, while in contact
//   stiffness_scale  k *= max(0, 1 + gain t)
// hi < lo inverts the window (high values give t = 0). Values are copied; NaN gives t = 0.
#include <cstdint>
#include <span>
#include <vector>

namespace tessera::mol::haptics {

enum class PropertyChannel : std::uint8_t { friction, stickiness, repulsion, stiffness_scale };
const char* to_string(PropertyChannel c);

class PropertyForceLaw {
 public:
  PropertyForceLaw() = default;
  PropertyForceLaw(std::span<const double> values, double lo, double hi, PropertyChannel channel, double gain);

  PropertyChannel channel() const { return channel_; }
  /// gain × t for the atom; 0 for an atom beyond the values.
  double amount(std::uint32_t atom) const;

 private:
  std::vector<double> values_;
  double lo_ = 0.0, hi_ = 1.0, gain_ = 0.0;
  PropertyChannel channel_ = PropertyChannel::friction;
};

}  // namespace tessera::mol::haptics
