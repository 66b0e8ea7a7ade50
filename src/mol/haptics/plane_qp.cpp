#include "mol/haptics/plane_qp.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace tessera::mol::haptics {

namespace {

// Normals whose Gram determinant is below this are treated as dependent (parallel planes, or a
// third plane through the line of two): adding one would make the projection ill-posed.
constexpr double dependent_det = 1e-10;

struct WorkingSet {
  std::array<int, 3> index{};
  int size = 0;
};

// Projection of goal onto the intersection of the working planes (as equalities), with the
// multipliers mu (goal + sum mu_i n_i); false when the normals are dependent.
bool project(const glm::dvec3& goal, std::span<const Plane> planes, const WorkingSet& w, glm::dvec3& t,
             std::array<double, 3>& mu) {
  t = goal;
  if (w.size == 0) return true;
  const Plane* p[3] = {&planes[w.index[0]], w.size > 1 ? &planes[w.index[1]] : nullptr, w.size > 2 ? &planes[w.index[2]] : nullptr};
  double rhs[3];
  for (int i = 0; i < w.size; ++i) rhs[i] = p[i]->b - glm::dot(p[i]->n, goal);
  if (w.size == 1) {
    mu[0] = rhs[0] / glm::dot(p[0]->n, p[0]->n);
  } else if (w.size == 2) {
    const glm::dmat2 g(glm::dot(p[0]->n, p[0]->n), glm::dot(p[0]->n, p[1]->n), glm::dot(p[1]->n, p[0]->n), glm::dot(p[1]->n, p[1]->n));
    if (glm::determinant(g) < dependent_det) return false;
    const glm::dvec2 m = glm::inverse(g) * glm::dvec2(rhs[0], rhs[1]);
    mu[0] = m.x, mu[1] = m.y;
  } else {
    glm::dmat3 g;
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) g[c][r] = glm::dot(p[c]->n, p[r]->n);
    if (glm::determinant(g) < dependent_det) return false;
    const glm::dvec3 m = glm::inverse(g) * glm::dvec3(rhs[0], rhs[1], rhs[2]);
    mu[0] = m.x, mu[1] = m.y, mu[2] = m.z;
  }
  for (int i = 0; i < w.size; ++i) t += mu[i] * p[i]->n;
  return true;
}

bool in_set(const WorkingSet& w, int i) { return std::find(w.index.begin(), w.index.begin() + w.size, i) != w.index.begin() + w.size; }

}  // namespace

glm::dvec3 closest_feasible(const glm::dvec3& start, const glm::dvec3& goal, std::span<const Plane> planes) {
  glm::dvec3 y = start;
  WorkingSet w;
  std::array<double, 3> mu{};
  // Each pass adds a blocking plane or drops one with a negative multiplier; the bound only
  // guards against cycling on degenerate input (four planes through one point).
  for (int pass = 0; pass < 4 * int(planes.size()) + 8; ++pass) {
    glm::dvec3 t;
    if (!project(goal, planes, w, t, mu)) {
      --w.size;  // the plane just added was dependent: stay where it stopped us
      return y;
    }
    const glm::dvec3 dir = t - y;
    if (glm::dot(dir, dir) > 1e-24) {
      double alpha = 1.0;
      int block = -1;
      for (int i = 0; i < int(planes.size()); ++i) {
        if (in_set(w, i)) continue;
        const double nd = glm::dot(planes[i].n, dir);
        if (nd >= -1e-15) continue;
        const double a = std::max(0.0, glm::dot(planes[i].n, y) - planes[i].b) / -nd;
        if (a < alpha) alpha = a, block = i;
      }
      y += alpha * dir;
      if (block >= 0) {
        if (w.size == 3) return y;
        w.index[w.size++] = block;
      }
      continue;
    }
    if (w.size == 0) return y;
    int worst = 0;
    for (int i = 1; i < w.size; ++i)
      if (mu[i] < mu[worst]) worst = i;
    if (mu[worst] >= -1e-12) return y;  // KKT: every active plane pushes outwards
    w.index[worst] = w.index[--w.size];
  }
  return y;
}

}  // namespace tessera::mol::haptics
