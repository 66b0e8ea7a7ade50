// Torus patches: the saddle a probe sweeps about an RS-edge. The probe's contact arc, between its
// contact points with the two atoms, revolved about the atoms' axis over the sweep angle; area and
// divergence-theorem flux in closed form. docs/ses.md "Torus patches".
#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

#include "mol/surface/ses_patches.hpp"

namespace tessera::mol::ses_detail {
namespace {

// An angle with the sines the primitives need, each computed once (the same calls as before).
struct Angle {
  double a, sin_a, cos_a, sin_2a;
  explicit Angle(double x) : a(x), sin_a(std::sin(x)), cos_a(std::cos(x)), sin_2a(std::sin(2 * x)) {}
};

// Primitives in α of the meridian integrands, with ρ(α) = R − r cos α the distance from the axis.
struct Meridian {
  double R, r;
  double rho(const Angle& a) const { return R * a.a - r * a.sin_a; }                               // ∫ ρ
  double cos_rho(const Angle& a) const { return R * a.sin_a - r * (a.a / 2 + a.sin_2a / 4); }       // ∫ cos α ρ
  double sin_rho(const Angle& a) const { return -R * a.cos_a - r * a.sin_a * a.sin_a / 2; }         // ∫ sin α ρ
  double radial(const Angle& a) const {                                                            // ∫ (R cos α − r) ρ
    return (R * R + r * r) * a.sin_a - R * r * (a.a / 2 + a.sin_2a / 4) - r * R * a.a;
  }
};

glm::dvec3 perpendicular_unit(const glm::dvec3& x, const glm::dvec3& w) {
  const glm::dvec3 q = x - glm::dot(x, w) * w;
  const double l = glm::length(q);
  if (l > 1e-12) return q / l;
  return glm::normalize(glm::cross(w, std::abs(w.x) < 0.6 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
}

}  // namespace

TorusWork torus_patch(const ReducedSurface& rs, std::uint32_t e, const glm::dvec3& origin, SesTorusPatch& p) {
  const RsEdge& edge = rs.edges[e];
  const double rp = rs.probe_radius;
  const glm::dvec4 A = rs.atoms[edge.atoms[0]], B = rs.atoms[edge.atoms[1]];
  const glm::dvec3 ai(A), aj(B), d = aj - ai;
  const double L = glm::length(d), si = A.w + rp, sj = B.w + rp;
  const glm::dvec3 w = d / L;
  const double ti = (L * L + si * si - sj * sj) / (2 * L);  // a_i to the torus centre along w
  const glm::dvec3 t = ai + ti * w;
  const double R = std::sqrt(std::max(0.0, si * si - ti * ti));

  TorusWork out;
  p.edge = e;
  p.atoms = edge.atoms;
  p.component = edge.component;
  p.center = t;
  p.axis = w;
  p.major_radius = R;
  p.minor_radius = rp;
  p.spindle = R < rp;
  const bool free_edge = edge.faces[0] == rs_none;
  const glm::dvec3 u = free_edge ? perpendicular_unit(glm::dvec3(1, 0, 0), w) : perpendicular_unit(rs.faces[edge.faces[0]].probe - t, w);
  const glm::dvec3 v = glm::cross(w, u);
  p.start_dir = u;
  p.end_dir = u;
  double phi = 2 * M_PI;
  if (!free_edge) {
    const glm::dvec3 p0 = rs.faces[edge.faces[0]].probe, p1 = rs.faces[edge.faces[1]].probe;
    p.end_dir = perpendicular_unit(p1 - t, w);
    phi = std::atan2(glm::dot(p.end_dir, v), glm::dot(p.end_dir, u));
    if (phi <= 0) phi += 2 * M_PI;
    // Two faces at one probe position (a triangulated degenerate face): no saddle between them.
    if (glm::distance(p0, p1) < 1e-9 * (1 + rp)) phi = 0;
  }
  p.sweep = phi;

  // Eq. 3.4: the centre divides a_i a_j as the probe's distances (the angle bisector from the
  // probe), so it is equidistant from both contact points and every point of the arc between.
  const glm::dvec3 probe = t + R * u;
  p.visibility_center = ai + (si / (si + sj)) * d;
  p.visibility_radius = glm::distance(ai + (A.w / si) * (probe - ai), p.visibility_center);

  // The contact arc in the meridian plane: α from atan2(z_i, R) to atan2(z_j, R), z along w from t.
  const double zi = -ti, zj = L - ti;
  const double alpha_i = std::atan2(zi, R), alpha_j = std::atan2(zj, R);
  const double alpha_split = std::atan2(zi + (si / (si + sj)) * L, R);  // towards the visibility centre
  // Spindle: ρ < 0 for |α| < acos(R/r); those points lie strictly inside every other probe of the sweep.
  std::array<std::array<double, 2>, 2> kept{{{alpha_i, alpha_j}, {0, 0}}};
  int n_kept = 1;
  if (p.spindle) {
    const double a0 = std::acos(R / rp);
    n_kept = 0;
    if (alpha_i < -a0) kept[n_kept++] = {alpha_i, std::min(alpha_j, -a0)};
    if (alpha_j > a0) kept[n_kept++] = {std::max(alpha_i, a0), alpha_j};
  }
  const Meridian m{R, rp};
  double s_rho = 0, s_rho_i = 0, s_cos = 0, s_sin = 0, s_rad = 0;
  for (int k = 0; k < n_kept; ++k) {
    const Angle lo(kept[k][0]), hi(kept[k][1]);
    const double rho_lo = m.rho(lo), rho_hi = m.rho(hi);
    s_rho += rho_hi - rho_lo;
    // ρ's primitive needs only sin: no Angle for the split point.
    const double cut = std::min(hi.a, alpha_split);
    s_rho_i += std::max(0.0, (cut == hi.a ? rho_hi : R * cut - rp * std::sin(cut)) - rho_lo) * (lo.a < alpha_split);
    s_cos += m.cos_rho(hi) - m.cos_rho(lo);
    s_sin += m.sin_rho(hi) - m.sin_rho(lo);
    s_rad += m.radial(hi) - m.radial(lo);
  }
  p.area = phi * rp * s_rho;
  out.atom_area = {phi * rp * s_rho_i, phi * rp * (s_rho - s_rho_i)};
  // x(θ, α) = t + ρ e(θ) + r sin α w, ν = cos α e(θ) − sin α w (towards the probe), dA = r ρ dθ dα:
  // (x − o)·ν = cos α (t − o)·e − sin α (t − o)·w + R cos α − r, and ∫ e dθ = sin φ u + (1 − cos φ) v.
  const glm::dvec3 to = t - origin, e_int = std::sin(phi) * u + (1 - std::cos(phi)) * v;
  out.flux = rp * (glm::dot(to, e_int) * s_cos - phi * glm::dot(to, w) * s_sin + phi * s_rad);

  out.cap_h = {ti / si, zj / sj};
  out.rho = {R / si, R / sj};
  return out;
}

CircleArc TorusWork::contact(const SesTorusPatch& p, int side) const {
  // On a_i's sphere y·w = ti/si, run backwards so the convex patch (away from a_j) is on the
  // left; on a_j's sphere y·w = −zj/sj, run forwards. The frame is the patch's: u, w × u.
  CircleArc c;
  c.axis = p.axis, c.e1 = p.start_dir, c.e2 = glm::cross(p.axis, p.start_dir);
  c.rho = rho[side];
  if (side == 0) c.h = cap_h[0], c.t0 = p.sweep, c.dt = -p.sweep;
  else c.h = -cap_h[1], c.t0 = 0, c.dt = p.sweep;
  return c;
}

}  // namespace tessera::mol::ses_detail
