#include "tessera/mol/haptics/property_force_law.hpp"

#include <algorithm>
#include <cmath>

namespace tessera::mol::haptics {

const char* to_string(PropertyChannel c) {
  switch (c) {
    case PropertyChannel::friction: return "friction";
    case PropertyChannel::stickiness: return "stickiness";
    case PropertyChannel::repulsion: return "repulsion";
    case PropertyChannel::stiffness_scale: return "stiffness_scale";
  }
  return "?";
}

PropertyForceLaw::PropertyForceLaw(std::span<const double> values, double lo, double hi, PropertyChannel channel, double gain)
    : values_(values.begin(), values.end()), lo_(lo), hi_(hi), gain_(gain), channel_(channel) {}

double PropertyForceLaw::amount(std::uint32_t atom) const {
  if (atom >= values_.size() || hi_ == lo_) return 0.0;
  const double t = (values_[atom] - lo_) / (hi_ - lo_);
  if (!std::isfinite(t)) return 0.0;
  return gain_ * std::clamp(t, 0.0, 1.0);
}

}  // namespace tessera::mol::haptics
