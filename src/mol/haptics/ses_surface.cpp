#include "tessera/mol/haptics/ses_surface.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tessera/mol/surface/reduced_surface.hpp"

namespace tessera::mol::haptics {

namespace {
constexpr double grid_slack = 1e-3;  // the grids hold float coordinates
// A candidate point of the boundary of U is buried when another inflated ball holds it by more
// than this (relative, on r²): candidates on two spheres at once must not bury each other by rounding.
constexpr double bury_tol = 1e-9;
constexpr std::uint32_t none = ~0u;

bool usable(const glm::dvec4& a) {
  return a.w > 0.0 && std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z) && std::isfinite(a.w);
}
}  // namespace

SesSurface::SesSurface(std::span<const glm::dvec4> atoms, double probe_radius, SesCandidates candidates)
    : probe_(std::max(0.0, probe_radius)), candidates_(candidates) {
  atoms_.reserve(atoms.size());
  for (const auto& a : atoms)
    if (usable(a)) atoms_.push_back(a);
  std::vector<glm::vec3> c;
  c.reserve(atoms_.size());
  for (const auto& a : atoms_) {
    c.emplace_back(a);
    max_radius_ = std::max(max_radius_, a.w);
  }
  grid_ = SpatialGrid(c, float(std::max(1.0, max_radius_ + probe_)));
  near_.reserve(atoms_.size());
  if (candidates_ != SesCandidates::reduced_surface) return;

  ReducedSurfaceParams rp;
  rp.probe_radius = probe_;
  rp.cavities = true;  // a probe in a cavity is free too
  rp.max_threads = 0;  // all cores (the result does not depend on it); this is not the servo thread
  const ReducedSurface rs = build_reduced_surface(atoms_, rp);
  if (!rs.status.ok() || rs.atoms.size() != atoms_.size()) {
    candidates_ = SesCandidates::brute_force;
    return;
  }
  rs_vertex_.assign(atoms_.size(), 0);
  for (const auto& comp : rs.component_vertices)
    for (auto v : comp) rs_vertex_[v] = 1;
  std::vector<std::vector<std::uint32_t>> partners(atoms_.size());
  for (const auto& e : rs.edges) partners[e.atoms[0]].push_back(e.atoms[1]);  // atoms[0] < atoms[1]
  pair_start_.assign(atoms_.size() + 1, 0);
  for (std::size_t i = 0; i < atoms_.size(); ++i) {
    auto& p = partners[i];
    std::sort(p.begin(), p.end());
    p.erase(std::unique(p.begin(), p.end()), p.end());
    pair_start_[i + 1] = pair_start_[i] + std::uint32_t(p.size());
    pair_partner_.insert(pair_partner_.end(), p.begin(), p.end());
  }
  std::vector<glm::vec3> probes;
  for (const auto& f : rs.faces) {
    triple_points_.push_back(f.probe);
    const glm::dvec3 mid = (glm::dvec3(atoms_[f.atoms[0]]) + glm::dvec3(atoms_[f.atoms[1]]) + glm::dvec3(atoms_[f.atoms[2]])) / 3.0;
    triple_normals_.push_back(glm::length(f.probe - mid) > 0.0 ? glm::normalize(f.probe - mid) : glm::dvec3(0, 0, 1));
    probes.emplace_back(f.probe);
  }
  triple_grid_ = SpatialGrid(probes, float(std::max(1.0, probe_)));
}

void SesSurface::gather(const glm::dvec3& x, double reach) const {
  near_.clear();
  grid_.for_each_within(glm::vec3(x), float(max_radius_ + probe_ + reach + grid_slack), [&](std::uint32_t i, float) {
    const glm::dvec3 c(atoms_[i]);
    const double rho = atoms_[i].w + probe_;
    const double r = glm::length(x - c);
    if (r < rho + reach) near_.push_back({c, rho, std::abs(r - rho), i});  // capacity = atom count
  });
  std::sort(near_.begin(), near_.end(), [](const Near& a, const Near& b) { return a.gap < b.gap; });
}

bool SesSurface::exposed(const glm::dvec3& p, std::uint32_t a, std::uint32_t b, std::uint32_t c) const {
  for (const auto& n : near_) {
    if (n.atom == a || n.atom == b || n.atom == c) continue;
    const glm::dvec3 v = p - n.centre;
    const double r2 = n.rho * n.rho;
    if (glm::dot(v, v) < r2 - bury_tol * r2) return false;
  }
  return true;
}

std::uint32_t SesSurface::nearest_vdw(const glm::dvec3& q) const {
  double best = std::numeric_limits<double>::infinity();
  std::uint32_t atom = no_atom;
  for (const auto& n : near_) {
    const double d = glm::length(q - n.centre) - (n.rho - probe_);
    if (d < best) best = d, atom = n.atom;
  }
  return atom;
}

bool SesSurface::circle_point(std::uint32_t i, std::uint32_t j, const glm::dvec3& x, glm::dvec3& p) const {
  const glm::dvec3 ai(atoms_[i]), aj(atoms_[j]);
  const glm::dvec3 axis = aj - ai;
  const double d = glm::length(axis);
  const double ri = atoms_[i].w + probe_, rj = atoms_[j].w + probe_;
  if (!(d > 0.0) || d >= ri + rj || d <= std::abs(ri - rj)) return false;
  const glm::dvec3 e = axis / d;
  const double h = (d * d + ri * ri - rj * rj) / (2.0 * d);
  const double rc = std::sqrt(std::max(0.0, ri * ri - h * h));
  const glm::dvec3 cc = ai + h * e;
  glm::dvec3 w = (x - cc) - glm::dot(x - cc, e) * e;
  const double wl = glm::length(w);
  // On the axis every circle point is equally near; any perpendicular will do.
  w = wl > 1e-12 ? w / wl : glm::normalize(glm::cross(e, std::abs(e.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
  p = cc + rc * w;
  return true;
}

// Radial projections of x onto the inflated spheres near it (nearest first, stopping once a gap
// exceeds the best found); rs_only: only atoms the reduced surface lists as exposed.
void SesSurface::radial_candidates(const glm::dvec3& x, bool rs_only, double& best, bool& found, FreeCentre& out) const {
  const auto count = std::uint32_t(near_.size());
  for (std::uint32_t i = 0; i < count && near_[i].gap < best; ++i) {
    if (rs_only && !rs_vertex_[near_[i].atom]) continue;
    const glm::dvec3 v = x - near_[i].centre;
    const double r = glm::length(v);
    const glm::dvec3 u = r > 0.0 ? v / r : glm::dvec3(0, 0, 1);
    const glm::dvec3 p = near_[i].centre + near_[i].rho * u;
    if (!exposed(p, near_[i].atom, none, none)) continue;
    best = near_[i].gap, found = true;
    out.centre = p, out.fallback_normal = u;
  }
}

// Spheres first: near_ is sorted by gap, which bounds every candidate's distance from below (a
// point of a circle or a triple point lies on each of its spheres), so the loops stop at the first
// sphere whose gap is already >= the best found.
void SesSurface::brute_candidates(const glm::dvec3& x, double& best, bool& found, FreeCentre& out) const {
  radial_candidates(x, false, best, found, out);
  const auto count = std::uint32_t(near_.size());
  for (std::uint32_t i = 0; i < count && near_[i].gap < best; ++i)
    for (std::uint32_t j = i + 1; j < count && near_[j].gap < best; ++j) {
      glm::dvec3 p;
      if (!circle_point(near_[i].atom, near_[j].atom, x, p)) continue;
      const double dist = glm::length(p - x);
      if (dist >= best || !exposed(p, near_[i].atom, near_[j].atom, none)) continue;
      best = dist, found = true;
      out.centre = p, out.fallback_normal = glm::normalize(p - 0.5 * (near_[i].centre + near_[j].centre));
    }
  for (std::uint32_t i = 0; i < count && near_[i].gap < best; ++i)
    for (std::uint32_t j = i + 1; j < count && near_[j].gap < best; ++j) {
      glm::dvec3 cp;
      if (!circle_point(near_[i].atom, near_[j].atom, x, cp) || glm::length(cp - x) >= best) continue;
      for (std::uint32_t k = j + 1; k < count && near_[k].gap < best; ++k) {
        const glm::dvec3 a1 = near_[i].centre, a2 = near_[j].centre, a3 = near_[k].centre;
        const double r1 = near_[i].rho, r2 = near_[j].rho, r3 = near_[k].rho;
        const double d = glm::length(a2 - a1);
        const glm::dvec3 ex = (a2 - a1) / d;
        const double ii = glm::dot(ex, a3 - a1);
        glm::dvec3 ey = a3 - a1 - ii * ex;
        const double jj = glm::length(ey);
        if (jj < 1e-9) continue;  // collinear centres: no isolated triple point
        ey /= jj;
        const glm::dvec3 ez = glm::cross(ex, ey);
        const double px = (r1 * r1 - r2 * r2 + d * d) / (2.0 * d);
        const double py = (r1 * r1 - r3 * r3 + ii * ii + jj * jj) / (2.0 * jj) - ii / jj * px;
        const double z2 = r1 * r1 - px * px - py * py;
        if (z2 < 0.0) continue;
        const double pz = std::sqrt(z2);
        for (double sign : {1.0, -1.0}) {
          const glm::dvec3 p = a1 + px * ex + py * ey + sign * pz * ez;
          const double dist = glm::length(p - x);
          if (dist >= best || !exposed(p, near_[i].atom, near_[j].atom, near_[k].atom)) continue;
          best = dist, found = true;
          out.centre = p, out.fallback_normal = glm::normalize(p - (a1 + a2 + a3) / 3.0);
        }
      }
    }
}

// The same minimum over the reduced surface's lists: exposed spheres only, exposed pairs only,
// and the exposed triple points straight from the face grid (no search, no exposure test).
void SesSurface::rs_candidates(const glm::dvec3& x, double& best, bool& found, FreeCentre& out) const {
  triple_grid_.for_each_within(glm::vec3(x), float(best + grid_slack), [&](std::uint32_t f, float) {
    const double dist = glm::length(triple_points_[f] - x);
    if (dist >= best) return;
    best = dist, found = true;
    out.centre = triple_points_[f], out.fallback_normal = triple_normals_[f];
  });
  radial_candidates(x, true, best, found, out);
  const auto count = std::uint32_t(near_.size());
  // Each pair is listed under its lower atom; both its gaps must be below best for it to matter,
  // so visiting it from that atom alone loses nothing.
  for (std::uint32_t i = 0; i < count && near_[i].gap < best; ++i) {
    const std::uint32_t a = near_[i].atom;
    for (std::uint32_t k = pair_start_[a]; k < pair_start_[a + 1]; ++k) {
      const std::uint32_t b = pair_partner_[k];
      glm::dvec3 p;
      if (!circle_point(a, b, x, p)) continue;
      const double dist = glm::length(p - x);
      if (dist >= best || !exposed(p, a, b, none)) continue;
      best = dist, found = true;
      out.centre = p, out.fallback_normal = glm::normalize(p - 0.5 * (glm::dvec3(atoms_[a]) + glm::dvec3(atoms_[b])));
    }
  }
}

bool SesSurface::free_centre(const glm::dvec3& x, double max_distance, FreeCentre& out) const {
  out = {};
  double best = max_distance;
  bool found = false;
  // The previous answer is a point of the boundary of U (the atoms do not move), so its distance
  // bounds this one from above; near the last query that prunes almost every candidate, and it
  // narrows the gather: a candidate nearer than best can only be buried by a ball within best.
  if (has_hint_ && glm::length(hint_ - x) < best) {
    best = glm::length(hint_ - x), found = true;
    out.centre = hint_, out.fallback_normal = hint_normal_;
  }
  gather(x, best + grid_slack);
  for (const auto& n : near_)
    if (glm::length(x - n.centre) < n.rho) out.inside_u = true;  // any reach sees every ball holding x
  if (!out.inside_u) {
    if (best < max_distance) gather(x, max_distance);  // closest() wants the nearest atom
    out = {};
    out.centre = x;
    return true;
  }
  if (candidates_ == SesCandidates::reduced_surface) rs_candidates(x, best, found, out);
  else brute_candidates(x, best, found, out);
  out.distance = best;
  if (found) hint_ = out.centre, hint_normal_ = out.fallback_normal, has_hint_ = true;
  return found;
}

bool SesSurface::nearest_free_centre(const glm::dvec3& x, double max_distance, glm::dvec3& centre) const {
  FreeCentre f;
  if (!free_centre(x, max_distance, f)) return false;
  centre = f.centre;
  return true;
}

bool SesSurface::closest(const glm::dvec3& x, double search_radius, SurfacePoint& out) const {
  if (!(search_radius >= 0.0) || atoms_.empty()) return false;
  FreeCentre f;
  if (!free_centre(x, probe_ + search_radius, f)) return false;  // deeper inside than the search
  if (!f.inside_u) {
    // x is itself a free probe centre: the nearest atom's contact point is on the SES.
    double best = std::numeric_limits<double>::infinity();
    const Near* nearest = nullptr;
    for (const auto& n : near_) {
      const double d = glm::length(x - n.centre) - (n.rho - probe_);
      if (d < best) best = d, nearest = &n;
    }
    if (!nearest || !(best <= search_radius)) return false;
    const glm::dvec3 v = x - nearest->centre;
    const double r = glm::length(v);
    const glm::dvec3 n = r > 0.0 ? v / r : glm::dvec3(0, 0, 1);
    out = {best, nearest->centre + (nearest->rho - probe_) * n, n, nearest->atom};
    return true;
  }
  const glm::dvec3 u = f.centre - x;
  const double d = glm::length(u);
  const glm::dvec3 n = d > 1e-12 ? u / d : f.fallback_normal;
  const double s = probe_ - d;
  if (!(std::abs(s) <= search_radius)) return false;
  out.distance = s;
  out.normal = n;
  out.point = f.centre - probe_ * n;
  out.atom = nearest_vdw(out.point);
  return true;
}

}  // namespace tessera::mol::haptics
