// Regions on the unit sphere bounded by circle arcs: area by Stokes about a pole outside the
// region, vector area in closed form, triangles cut by caps. docs/ses.md "Sphere patches".
#include "mol/surface/ses_sphere.hpp"

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

namespace tessera::mol::ses_detail {
namespace {

constexpr double two_pi = 2 * M_PI;

void sincos_of(double x, double& s, double& c) {
  s = std::sin(x);  // GCC fuses the pair into one sincos call
  c = std::cos(x);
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

// Splits `arc` at its crossings with every circle in `others` (its own excluded by the caller),
// into `buf` (2 + 2 per other circle), sorted.
std::span<double> split_points(const CircleArc& arc, std::span<const CircleArc> others, std::span<double> buf) {
  std::size_t n_s = 0;
  buf[n_s++] = 0.0;
  buf[n_s++] = std::abs(arc.dt);
  glm::dvec3 pts[2];
  for (const auto& o : others) {
    const int n = circle_intersections(arc.axis, arc.h, o.axis, o.h, pts);
    for (int k = 0; k < n; ++k) {
      const double sk = along(arc, arc.param(pts[k]));
      if (sk > 1e-12 && sk < std::abs(arc.dt) - 1e-12) buf[n_s++] = sk;
    }
  }
  std::sort(buf.begin(), buf.begin() + n_s);
  return buf.first(n_s);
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
  if (arc.h == 0) return 0.5 * (arc.rho * arc.rho * arc.dt * arc.axis);  // a great circle: no trig needed
  auto c = [&](double t) { return std::cos(t) * arc.e1 + std::sin(t) * arc.e2; };
  return 0.5 * (arc.rho * arc.rho * arc.dt * arc.axis +
                arc.h * arc.rho * glm::cross(arc.axis, c(arc.t0 + arc.dt) - c(arc.t0)));
}

RegionMeasure region_measure(std::span<const CircleArc> arcs, const glm::dvec3& pole) {
  RegionMeasure m;
  const glm::dvec3 north = -pole;
  for (const auto& arc : arcs) {
    m.vector_area += arc_vector_area(arc);
    // With y × y' = rho² axis − h rho c(t) and rho² + h² = 1 the integrand (y × y')·N / (1 + y·N)
    // is −h + B / (D + kappa cos(t − delta)), B = h + axis·N, D = 1 + h axis·N, kappa = rho |c·N|;
    // D² − kappa² = B², so its primitive is −h t + 2 G(t), G = atan2(B sin x, A cos x) unwrapped,
    // x = (t − delta)/2, A = D + kappa (docs/ses.md "Sphere patches"). No quadrature, no sampling.
    const double an = glm::dot(arc.axis, north), e1n = glm::dot(arc.e1, north), e2n = glm::dot(arc.e2, north);
    const double K = std::sqrt(e1n * e1n + e2n * e2n), kappa = arc.rho * K;
    // (cos δ/2, sin δ/2) up to a common sign (which negates both end vectors, not the angle
    // between them), from (e1n, e2n) = K (cos δ, sin δ) without atan2: K (1 + cos δ, sin δ) or
    // K (sin δ, 1 − cos δ), whichever does not cancel. Any δ when kappa = 0 (then G = ±x/2).
    glm::dvec2 half(1, 0);
    if (K > 0) half = glm::normalize(e1n >= 0 ? glm::dvec2(K + e1n, e2n) : glm::dvec2(e2n, K - e1n));
    const double A = 1 + arc.h * an + kappa, B = arc.h + an;
    // ΔG is the angle between (A cos x, B sin x) at both ends; G gains less than π over half a
    // turn of t, so pieces of at most π keep atan2 on its principal branch.
    const int pieces = std::abs(arc.dt) > M_PI ? 2 : 1;
    const double step = arc.dt / pieces;
    auto end = [&](double t, double& s, double& c) {  // sin x, cos x with x = (t − δ)/2
      double st, ct;
      sincos_of(0.5 * t, st, ct);
      c = ct * half.x + st * half.y;
      s = st * half.x - ct * half.y;
    };
    double s0, c0;
    end(arc.t0, s0, c0);
    for (int k = 0; k < pieces; ++k) {
      double s1, c1;
      end(arc.t0 + (k + 1) * step, s1, c1);
      const double dG = std::atan2(A * B * (c0 * s1 - s0 * c1), A * A * c0 * c1 + B * B * s0 * s1);
      m.area += -arc.h * step + 2 * dG;
      s0 = s1, c0 = c1;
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
  std::vector<double> split_buf;
  for (std::size_t i = 0; i < circles.size(); ++i) {
    others.clear();
    for (std::size_t j = 0; j < circles.size(); ++j)
      if (j != i && !(i < 3 && j < 3)) others.push_back(circles[j]);  // sides meet only at corners
    split_buf.resize(2 + 2 * others.size());
    const std::span<const double> s = split_points(circles[i], others, split_buf);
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

TriangleSides triangle_sides(const std::array<glm::dvec3, 3>& u) {
  TriangleSides sides;
  for (int k = 0; k < 3; ++k) sides[k] = great_arc(u[k], u[(k + 1) % 3]);
  return sides;
}

bool cap_cuts_triangle(const std::array<glm::dvec3, 3>& u, const Cap& cap) { return cap_cuts_triangle(triangle_sides(u), u, cap); }

bool cap_cuts_triangle(const TriangleSides& sides, const std::array<glm::dvec3, 3>& u, const Cap& cap) {
  const CircleArc circle = full_circle(cap.axis, cap.h);
  std::array<double, 8> buf;  // the ends and at most two crossings per side
  const std::span<const double> s = split_points(circle, sides, buf);
  for (std::size_t k = 0; k + 1 < s.size(); ++k) {
    const glm::dvec3 mid = circle.at(0.5 * (s[k] + s[k + 1]));
    bool inside = true;
    for (const auto& side : sides) inside = inside && glm::dot(mid, side.axis) > 0;
    if (inside) return true;
  }
  return glm::dot(u[0], cap.axis) > cap.h;  // the circle stays out of the triangle: inside it or not at all
}

double triangle_max_dot(const TriangleSides& sides, const std::array<glm::dvec3, 3>& u, const glm::dvec3& q) {
  // Inside (left of every side): q itself. Else the nearest point is on a side: the foot of q on
  // its great circle when that lies between the side's ends, else a corner.
  const std::array<double, 3> d{glm::dot(q, sides[0].axis), glm::dot(q, sides[1].axis), glm::dot(q, sides[2].axis)};
  if (d[0] > 0 && d[1] > 0 && d[2] > 0) return 1;
  double best = std::max({glm::dot(q, u[0]), glm::dot(q, u[1]), glm::dot(q, u[2])});
  for (int k = 0; k < 3; ++k) {
    const glm::dvec3& n = sides[k].axis;
    const glm::dvec3 foot = q - d[k] * n;
    if (glm::dot(glm::cross(u[k], foot), n) > 0 && glm::dot(glm::cross(foot, u[(k + 1) % 3]), n) > 0) best = std::max(best, glm::length(foot));
  }
  return best;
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
