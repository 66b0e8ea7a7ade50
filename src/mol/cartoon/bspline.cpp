#include "tessera/mol/cartoon/bspline.hpp"

#include <algorithm>

namespace tessera::mol {

std::array<float, 4> bspline_weights(float s) {
  const float s2 = s * s, s3 = s2 * s, u = 1.0f - s;
  return {u * u * u / 6.0f, (3.0f * s3 - 6.0f * s2 + 4.0f) / 6.0f, (-3.0f * s3 + 3.0f * s2 + 3.0f * s + 1.0f) / 6.0f,
          s3 / 6.0f};
}

std::array<float, 4> bspline_derivative_weights(float s) {
  const float s2 = s * s, u = 1.0f - s;
  return {-0.5f * u * u, 0.5f * (3.0f * s2 - 4.0f * s), 0.5f * (-3.0f * s2 + 2.0f * s + 1.0f), 0.5f * s2};
}

void bspline_control_points(std::span<const glm::vec3> nodes, bool interpolate, std::vector<glm::vec3>& out) {
  const std::size_t n = nodes.size();
  out.resize(n < 2 ? n : n + 2);
  if (n < 2) {
    std::copy(nodes.begin(), nodes.end(), out.begin());
    return;
  }
  glm::vec3* c = out.data() + 1;  // c[-1] .. c[n]
  std::copy(nodes.begin(), nodes.end(), c);
  if (interpolate && n > 2) {
    // Thomas algorithm on c[1..n-2]: c[i-1] + 4 c[i] + c[i+1] = 6 node[i], c[0] and c[n-1] fixed
    // (the reflected phantoms make the end rows read c[0] = node[0]). Diagonally dominant: stable.
    // The modified super-diagonal is kept in a small buffer per call; n is a chain's length.
    std::vector<float> sup(n);
    float diag = 4.0f;
    for (std::size_t i = 1; i + 1 < n; ++i) {
      glm::vec3 rhs = 6.0f * nodes[i];
      if (i == 1) rhs -= nodes[0];
      if (i + 2 == n) rhs -= nodes[n - 1];
      if (i > 1) {
        diag = 4.0f - sup[i - 1];
        rhs -= c[i - 1];
      }
      c[i] = rhs / diag;
      sup[i] = 1.0f / diag;
    }
    for (std::size_t i = n - 2; i >= 2; --i) c[i - 1] -= sup[i - 1] * c[i];
  }
  c[-1] = 2.0f * c[0] - c[1];
  c[n] = 2.0f * c[n - 1] - c[n - 2];
}

std::vector<glm::vec3> bspline_control_points(std::span<const glm::vec3> nodes, bool interpolate) {
  std::vector<glm::vec3> out;
  bspline_control_points(nodes, interpolate, out);
  return out;
}

void sample_bspline(std::span<const glm::vec3> controls, int segments, std::vector<glm::vec3>& points,
                    std::vector<glm::vec3>* derivatives) {
  points.clear();
  if (derivatives) derivatives->clear();
  if (controls.size() < 4 || segments < 1) return;
  const std::size_t sections = controls.size() - 3;
  const std::size_t count = sections * std::size_t(segments) + 1;
  points.resize(count);
  if (derivatives) derivatives->resize(count);
  // The weights depend on the sample's place in its section only: computed once per call.
  std::vector<std::array<float, 4>> w(std::size_t(segments) + 1), dw(std::size_t(segments) + 1);
  for (int k = 0; k <= segments; ++k) {
    w[k] = bspline_weights(float(k) / float(segments));
    dw[k] = bspline_derivative_weights(float(k) / float(segments));
  }
  std::size_t j = 0;
  for (std::size_t sec = 0; sec < sections; ++sec) {
    const glm::vec3* c = controls.data() + sec;
    const int last = sec + 1 == sections ? segments : segments - 1;  // the joint belongs to the next section
    for (int k = 0; k <= last; ++k, ++j) {
      const auto& a = w[k];
      points[j] = a[0] * c[0] + a[1] * c[1] + a[2] * c[2] + a[3] * c[3];
      if (derivatives) {
        const auto& d = dw[k];
        (*derivatives)[j] = d[0] * c[0] + d[1] * c[1] + d[2] * c[2] + d[3] * c[3];
      }
    }
  }
}

}  // namespace tessera::mol
