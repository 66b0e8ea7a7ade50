#include "tessera/app/layers/pathline_colors.hpp"

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

namespace tessera::app {

glm::vec3 pathline_time_color(double t) {
  static const glm::vec3 stops[4] = {{1, 0, 0}, {1, 1, 0}, {0, 1, 1}, {0, 0, 1}};
  const double s = std::clamp(t, 0.0, 1.0) * 3.0;
  const int i = std::min(int(s), 2);
  return glm::mix(stops[i], stops[i + 1], float(s - i));
}

double speed_saturation(double speed, double fast) {
  if (!(fast > 0)) return 1.0;
  return std::clamp(1.0 - speed / fast, 0.0, 1.0);
}

glm::vec3 desaturate(const glm::vec3& c, double saturation) {
  const float lum = 0.299f * c.x + 0.587f * c.y + 0.114f * c.z;
  return glm::mix(glm::vec3(lum), c, float(std::clamp(saturation, 0.0, 1.0)));
}

double direction_luminance(double phase) {
  const double f = phase - std::floor(phase);
  return 0.45 + 0.55 * f;
}

glm::vec3 edge_direction_color(double t) {
  return glm::mix(glm::vec3(1.0f, 0.85f, 0.0f), glm::vec3(0.1f, 0.25f, 1.0f), float(std::clamp(t, 0.0, 1.0)));
}

}  // namespace tessera::app
