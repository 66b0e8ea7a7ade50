// Regions on the unit sphere bounded by circle arcs: area by Stokes about a pole outside the
// region, vector area in closed form, triangles cut by caps. docs/ses.md "Sphere patches".
#include "mol/surface/ses_sphere.hpp"

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

namespace tessera::mol::ses_detail {
namespace {

constexpr double two_pi = 2 * M_PI;

// 8-point Gauss–Legendre on [-1, 1].
constexpr std::array<double, 4> gl_x{0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363};
constexpr std::array<double, 4> gl_w{0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};

template <class F>
double gauss(const F& f, double a, double b) {
  const double m = 0.5 * (a + b), r = 0.5 * (b - a);
  double s = 0;
  for (int k = 0; k < 4; ++k) s += gl_w[k] * (f(m - r * gl_x[k]) + f(m + r * gl_x[k]));
  return s * r;
}

// Bisect until the two halves agree with the whole: the integrand is analytic on the arc but
// steep where the arc passes close to the pole.
template <class F>
double adaptive(const F& f, double a, double b, double whole, int depth) {
  const double m = 0.5 * (a + b), left = gauss(f, a, m), right = gauss(f, m, b);
  if (depth == 0 || std::abs(left + right - whole) < 1e-14 * (1 + std::abs(whole))) return left + right;
  return adaptive(f, a, m, left, depth - 1) + adaptive(f, m, b, right, depth - 1);
}

glm::dvec3 any_perpendicular(const glm::dvec3& a) {
  return glm::normalize(glm::cross(a, std::abs(a.x) < 0.6 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
}

// Distance along the arc's direction of travel from its start to parameter t, in [0, 2π).
double along(const CircleArc& arc, double t) {
  double s = (t - arc.t0) * (arc.dt < 0 ? -1.0 : 1.0);
  s = std::fmod(s, two_pi);
  return s < 0 ? s + two_pi : s;
}

CircleArc sub_arc(const CircleArc& arc, double s0, double s1) {
  CircleArc a = arc;
  const double sgn = arc.dt < 0 ? -1.0 : 1.0;
  a.t0 = arc.t0 + sgn * s0;
  a.dt = sgn * (s1 - s0);
  return a;
}

// Splits `arc` at its crossings with every circle in `others` (its own excluded by the caller).
std::vector<double> split_points(const CircleArc& arc, std::span<const CircleArc> others) {
  std::vector<double> s{0.0, std::abs(arc.dt)};
  glm::dvec3 pts[2];
  for (const auto& o : others) {
    const int n = circle_intersections(arc.axis, arc.h, o.axis, o.h, pts);
    for (int k = 0; k < n; ++k) {
      const double sk = along(arc, arc.param(pts[k]));
      if (sk > 1e-12 && sk < std::abs(arc.dt) - 1e-12) s.push_back(sk);
    }
  }
  std::sort(s.begin(), s.end());
  return s;
}

}  // namespace

glm::dvec3 CircleArc::at(double t) const { return h * axis + rho * (std::cos(t) * e1 + std::sin(t) * e2); }

double CircleArc::param(const glm::dvec3& y) const {
  const glm::dvec3 d = y - h * axis;
  return std::atan2(glm::dot(d, e2), glm::dot(d, e1));
}

CircleArc full_circle(const glm::dvec3& axis, double h) {
  CircleArc c;
  c.axis = axis;
  c.e1 = any_perpendicular(axis);
  c.e2 = glm::cross(axis, c.e1);
  c.h = h;
  c.rho = std::sqrt(std::max(0.0, 1 - h * h));
  c.t0 = 0;
  c.dt = two_pi;
  return c;
}

CircleArc great_arc(const glm::dvec3& a, const glm::dvec3& b) {
  CircleArc c;
  const glm::dvec3 n = glm::cross(a, b);
  c.axis = glm::normalize(n);
  c.e1 = a;
  c.e2 = glm::cross(c.axis, a);
  c.h = 0;
  c.rho = 1;
  c.t0 = 0;
  c.dt = std::atan2(glm::length(n), glm::dot(a, b));
  return c;
}

glm::dvec3 arc_vector_area(const CircleArc& arc) {
  // y × y' = h rho (axis × c'(t)) + rho² axis, with c(t) = cos t e1 + sin t e2.
  auto c = [&](double t) { return std::cos(t) * arc.e1 + std::sin(t) * arc.e2; };
  return 0.5 * (arc.rho * arc.rho * arc.dt * arc.axis +
                arc.h * arc.rho * glm::cross(arc.axis, c(arc.t0 + arc.dt) - c(arc.t0)));
}

RegionMeasure region_measure(std::span<const CircleArc> arcs, const glm::dvec3& pole) {
  RegionMeasure m;
  const glm::dvec3 north = -pole;
  for (const auto& arc : arcs) {
    m.vector_area += arc_vector_area(arc);
    const double hr = arc.h * arc.rho, rr = arc.rho * arc.rho;
    const double an = glm::dot(arc.axis, north), e1n = glm::dot(arc.e1, north), e2n = glm::dot(arc.e2, north);
    const glm::dvec3 ax1 = glm::cross(arc.axis, arc.e1), ax2 = glm::cross(arc.axis, arc.e2);
    const double ax1n = glm::dot(ax1, north), ax2n = glm::dot(ax2, north);
    // (1 − cos θ) dφ = (y × y')·N / (1 + y·N) dt about N = −pole.
    auto f = [&](double t) {
      const double ct = std::cos(t), st = std::sin(t);
      const double num = rr * an + hr * (-st * ax1n + ct * ax2n);
      const double den = 1 + arc.h * an + arc.rho * (ct * e1n + st * e2n);
      return num / den;
    };
    const int pieces = std::max(1, int(std::ceil(std::abs(arc.dt) / (M_PI / 4))));
    const double step = arc.dt / pieces;
    for (int k = 0; k < pieces; ++k) {
      const double a = arc.t0 + k * step, b = a + step;
      m.area += adaptive(f, a, b, gauss(f, a, b), 20);
    }
  }
  return m;
}

int circle_intersections(const glm::dvec3& m1, double h1, const glm::dvec3& m2, double h2, glm::dvec3 out[2]) {
  const double g = glm::dot(m1, m2), q = 1 - g * g;
  if (q < 1e-14) return 0;
  const double a = (h1 - h2 * g) / q, b = (h2 - h1 * g) / q;
  const glm::dvec3 base = a * m1 + b * m2;
  const double c2 = (1 - glm::dot(base, base)) / q;
  if (!(c2 > 0)) return 0;
  const glm::dvec3 off = std::sqrt(c2) * glm::cross(m1, m2);
  out[0] = base + off;
  out[1] = base - off;
  return 2;
}

std::vector<CircleArc> cut_triangle_boundary(const std::array<glm::dvec3, 3>& u, std::span<const Cap> caps) {
  std::vector<CircleArc> circles;  // the three sides, then the caps' circles run clockwise (holes)
  for (int k = 0; k < 3; ++k) circles.push_back(great_arc(u[k], u[(k + 1) % 3]));
  for (const auto& cap : caps) {
    CircleArc c = full_circle(cap.axis, cap.h);
    c.dt = -two_pi;
    circles.push_back(c);
  }
  auto in_cap = [&](const glm::dvec3& y, std::size_t skip) {
    for (std::size_t k = 0; k < caps.size(); ++k)
      if (k != skip && glm::dot(y, caps[k].axis) > caps[k].h) return true;
    return false;
  };
  auto in_triangle = [&](const glm::dvec3& y) {
    for (int k = 0; k < 3; ++k)
      if (glm::dot(y, circles[k].axis) <= 0) return false;
    return true;
  };
  std::vector<CircleArc> out;
  std::vector<CircleArc> others;
  for (std::size_t i = 0; i < circles.size(); ++i) {
    others.clear();
    for (std::size_t j = 0; j < circles.size(); ++j)
      if (j != i && !(i < 3 && j < 3)) others.push_back(circles[j]);  // sides meet only at corners
    const std::vector<double> s = split_points(circles[i], others);
    for (std::size_t k = 0; k + 1 < s.size(); ++k) {
      if (s[k + 1] - s[k] < 1e-13) continue;
      const CircleArc piece = sub_arc(circles[i], s[k], s[k + 1]);
      const glm::dvec3 mid = piece.at(piece.t0 + 0.5 * piece.dt);
      const bool keep = i < 3 ? !in_cap(mid, caps.size()) : in_triangle(mid) && !in_cap(mid, i - 3);
      if (keep) out.push_back(piece);
    }
  }
  return out;
}

bool cap_cuts_triangle(const std::array<glm::dvec3, 3>& u, const Cap& cap) {
  std::array<CircleArc, 3> sides;
  for (int k = 0; k < 3; ++k) sides[k] = great_arc(u[k], u[(k + 1) % 3]);
  const CircleArc circle = full_circle(cap.axis, cap.h);
  const std::vector<double> s = split_points(circle, sides);
  for (std::size_t k = 0; k + 1 < s.size(); ++k) {
    const glm::dvec3 mid = circle.at(0.5 * (s[k] + s[k + 1]));
    bool inside = true;
    for (const auto& side : sides) inside = inside && glm::dot(mid, side.axis) > 0;
    if (inside) return true;
  }
  return glm::dot(u[0], cap.axis) > cap.h;  // the circle stays out of the triangle: inside it or not at all
}

double triangle_excess(const std::array<glm::dvec3, 3>& u, std::array<double, 3>* angles) {
  const double triple = glm::dot(u[0], glm::cross(u[1], u[2]));
  const double e = 2 * std::atan2(std::abs(triple), 1 + glm::dot(u[0], u[1]) + glm::dot(u[1], u[2]) + glm::dot(u[2], u[0]));
  if (angles)
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3 &a = u[k], &b = u[(k + 1) % 3], &c = u[(k + 2) % 3];
      const glm::dvec3 tb = b - glm::dot(a, b) * a, tc = c - glm::dot(a, c) * a;
      (*angles)[k] = std::atan2(glm::length(glm::cross(tb, tc)), glm::dot(tb, tc));
    }
  return e;
}

}  // namespace tessera::mol::ses_detail
