// A cheap proof that an atom is buried (no probe can touch it), so the restart that looks for
// cavities need not treat its pairs. The grown sphere is cut into patches round fixed directions;
// a patch is covered when one neighbour's cap holds all of it (the patch's angular radius is
// added to the angle test). Every patch covered proves burial; anything else proves nothing and
// the pairs are treated exactly.
#include <algorithm>
#include <array>
#include <cmath>

#include "rs_internal.hpp"

namespace tessera::mol::rs {
namespace {

struct Cap {
  glm::dvec3 axis{0.0};
  double cos_a = 1, sin_a = 0;  // cos, sin of the angular radius on the grown sphere, shrunk by the tolerance
};

constexpr int max_depth = 6;  // icosahedron triangles (63° edges) down to ~1° across

/// The icosahedron: 20 triangles cover the sphere; the biggest caps (bonded neighbours, 60–80°)
/// hold its 37° patches at once, where octants (55°) need one more level for all.
struct Icosahedron {
  glm::dvec3 v[12];
  int f[20][3];
  Icosahedron() {
    const double g = (1 + std::sqrt(5.0)) / 2;
    const double c[12][3] = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0}, {0, -1, g}, {0, 1, g},
                             {0, -1, -g}, {0, 1, -g}, {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
    for (int k = 0; k < 12; ++k) v[k] = glm::normalize(glm::dvec3(c[k][0], c[k][1], c[k][2]));
    const int t[20][3] = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                          {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                          {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
    for (int k = 0; k < 20; ++k)
      for (int a = 0; a < 3; ++a) f[k][a] = t[k][a];
  }
};
const Icosahedron ico;

class Coverage {
 public:
  /// Starts on one atom's caps (kept by reference).
  void reset(const std::vector<Cap>& caps) {
    caps_ = &caps;
    last_ = ~std::size_t(0);
    active_[0].clear();
    for (std::uint32_t k = 0; k < caps.size(); ++k) active_[0].push_back(k);
  }

  /// True when caps strictly hold every point of the spherical triangle (a, b, c). Only the caps
  /// that reach the parent patch are looked at; a child sees those that reach it (dropping one
  /// too many only proves less).
  bool covered(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, int depth) {
    const glm::dvec3 m = glm::normalize(a + b + c);
    // The patch's angular radius r (no trigonometry: its cosine and sine).
    const double cr = std::min({1.0, glm::dot(m, a), glm::dot(m, b), glm::dot(m, c)}), sr = std::sqrt(std::max(0.0, 1 - cr * cr));
    // The cap that held the last patch likely holds its neighbour too.
    if (last_ < caps_->size()) {
      const Cap& cap = (*caps_)[last_];
      if (cap.cos_a < cr && glm::dot(m, cap.axis) > cap.cos_a * cr + cap.sin_a * sr) return true;
    }
    bool centre_inside = false;
    const std::vector<std::uint32_t>& in = active_[std::size_t(depth)];
    std::vector<std::uint32_t>& out = active_[std::size_t(depth) + 1];
    out.clear();
    for (std::uint32_t k : in) {
      const Cap& cap = (*caps_)[k];
      const double d = glm::dot(m, cap.axis);
      // Holds the whole patch: angle(m, axis) + r < angle, i.e. d > cos(angle − r).
      if (cap.cos_a < cr && d > cap.cos_a * cr + cap.sin_a * sr) {
        last_ = k;
        return true;
      }
      centre_inside = centre_inside || d > cap.cos_a;
      // Reaches the patch: angle(m, axis) < angle + r (always when angle + r > π).
      if (cap.cos_a < -cr || d > cap.cos_a * cr - cap.sin_a * sr - 1e-12) out.push_back(k);
    }
    if (!centre_inside || depth == max_depth) return false;  // a free point, or too fine to say
    const glm::dvec3 ab = glm::normalize(a + b), bc = glm::normalize(b + c), ca = glm::normalize(c + a);
    // The children read active_[depth + 1] and write only deeper levels.
    return covered(a, ab, ca, depth + 1) && covered(ab, b, bc, depth + 1) && covered(ca, bc, c, depth + 1) &&
           covered(ab, bc, ca, depth + 1);
  }

 private:
  const std::vector<Cap>* caps_ = nullptr;
  std::size_t last_ = ~std::size_t(0);
  std::array<std::vector<std::uint32_t>, max_depth + 2> active_;
};

}  // namespace

std::vector<std::uint8_t> proven_buried(const AtomTable& t, std::span<const std::uint8_t> skip) {
  const std::size_t n = t.spheres.size();
  std::vector<std::uint8_t> buried(n, 0);
  dynamic_chunks(n, 512, t.threads, [&](std::size_t b, std::size_t e) {
    std::vector<Cap> caps;
    Coverage cov;
    for (std::size_t i = b; i < e; ++i) {
      if (t.state[i] != AtomState::usable || skip[i] || t.neighbours(std::uint32_t(i)).empty()) continue;
      const Sphere si = t.spheres[i];
      caps.clear();
      for (std::uint32_t k : t.neighbours(std::uint32_t(i))) {
        const Sphere& sk = t.spheres[k];
        const glm::dvec3 d = sk.c - si.c;
        const double dist = glm::length(d), sk_in = sk.s - 4 * t.tol;
        // Cap of k on sphere i: cos θ = (s_i² + |d|² − s_k²) / (2 s_i |d|), a touching neighbour covers nothing.
        const double c = (si.s * si.s + dist * dist - sk_in * sk_in) / (2 * si.s * dist);
        if (c >= 1) continue;
        const double cos_a = std::max(-1.0, c);
        caps.push_back({d / dist, cos_a, std::sqrt(std::max(0.0, 1 - cos_a * cos_a))});
      }
      // Big caps (over ~70°) first: they hold the most patches (a partition, not a sort: the
      // answer does not depend on the order, only the time to find a holding cap).
      std::partition(caps.begin(), caps.end(), [](const Cap& x) { return x.cos_a < 0.35; });
      cov.reset(caps);
      bool all = !caps.empty();
      for (int f = 0; f < 20 && all; ++f) all = cov.covered(ico.v[ico.f[f][0]], ico.v[ico.f[f][1]], ico.v[ico.f[f][2]], 0);
      buried[i] = all;
    }
  });
  return buried;
}

}  // namespace tessera::mol::rs
