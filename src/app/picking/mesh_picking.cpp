#include "tessera/app/picking/mesh_picking.hpp"

#include <algorithm>

#include "tessera/app/mesh_document.hpp"
#include "tessera/core/parallel.hpp"

namespace tessera::app {

std::optional<MeshPick> pick(const MeshDocument& doc, const glm::dvec3& o, const glm::dvec3& d) {
  const auto& m = doc.model();
  auto hit = doc.require_bvh().intersect(o, d);
  if (!hit) return std::nullopt;
  MeshPick p;
  p.shell = doc.require_geometry().triangle_shells[hit->triangle];
  p.point = hit->point;
  double best = 1e300;
  const auto c = m.shell_corners(std::size_t(p.shell));
  for (int k = 0; k < m.shell_corner_count(std::size_t(p.shell)); ++k) {
    const double dist = glm::length(m.node_position(std::size_t(c[k])) - hit->point);
    if (dist < best) { best = dist; p.node = c[k]; }
  }
  return p;
}

namespace {

bool inside(std::span<const glm::dvec2> poly, const glm::dvec2& p) {
  bool in = false;  // even-odd rule
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++)
    if ((poly[i].y > p.y) != (poly[j].y > p.y) &&
        p.x < (poly[j].x - poly[i].x) * (p.y - poly[i].y) / (poly[j].y - poly[i].y) + poly[i].x)
      in = !in;
  return in;
}

}  // namespace

std::size_t select_in_polygon(MeshDocument& doc, std::span<const glm::dvec2> poly, const glm::dmat4& vp, bool elements, bool add,
                              bool visible_only) {
  fe::EntitySet sel = doc.selection();
  if (!add) { sel.nodes.clear(); sel.shells.clear(); }
  if (poly.size() < 3) {
    doc.set_selection(std::move(sel));
    return 0;
  }
  const auto& m = doc.model();
  // Visibility: a ray from the near plane through the point; anything drawn in front of it, other
  // than the element itself (or one the node is a corner of), hides it. Embree holds floats, so
  // "in front" allows a small fraction of the model size.
  std::vector<std::uint8_t> drawn_node;
  const std::vector<std::uint8_t>* drawn_shell = nullptr;
  const std::vector<std::int32_t>* tri_shell = nullptr;
  const TriangleBvh* bvh = nullptr;
  double tol = 0;
  glm::dmat4 inv(1.0);
  if (visible_only) {
    inv = glm::inverse(vp);
    bvh = &doc.require_bvh();
    tri_shell = &doc.require_geometry().triangle_shells;
    drawn_shell = &doc.require_shown_shells();
    drawn_node.assign(m.node_count(), 0);
    for (std::size_t e = 0; e < drawn_shell->size(); ++e)
      if ((*drawn_shell)[e]) {
        const auto c = m.shell_corners(e);
        for (int k = 0; k < m.shell_corner_count(e); ++k) drawn_node[std::size_t(c[k])] = 1;
      }
    const Bounds b = m.bounds();
    tol = 1e-4 * (b.empty() ? 1.0 : glm::length(b.hi - b.lo));
  }
  auto visible = [&](const glm::dvec3& w, const glm::dvec2& ndc, auto&& is_own) {
    glm::dvec4 n = inv * glm::dvec4(ndc, -1.0, 1.0);
    const glm::dvec3 from = glm::dvec3(n) / n.w;
    const double dist = glm::length(w - from);
    if (dist <= tol) return true;
    auto hit = bvh->intersect(from, (w - from) / dist, dist - tol);
    return !hit || is_own((*tri_shell)[hit->triangle]);
  };
  auto project = [&](const glm::dvec3& w, glm::dvec2& out) {
    glm::dvec4 c = vp * glm::dvec4(w, 1.0);
    if (c.w <= 0) return false;
    out = glm::dvec2(c) / c.w;
    return true;
  };
  // Candidates are independent (each may cast a ray): decide them in parallel chunks, then append
  // in index order.
  const std::size_t count = elements ? m.shell_count() : m.node_count();
  std::vector<std::uint8_t> take(count, 0);
  parallel_chunks(count, 4096, [&](std::size_t begin, std::size_t end) {
    glm::dvec2 s;
    for (std::size_t i = begin; i < end; ++i) {
      if (elements) {
        glm::dvec3 cen(0.0);
        const auto c = m.shell_corners(i);
        const int k = m.shell_corner_count(i);
        for (int j = 0; j < k; ++j) cen += m.node_position(std::size_t(c[j]));
        cen /= double(k);
        if (!project(cen, s) || !inside(poly, s)) continue;
        if (visible_only && (!(*drawn_shell)[i] || !visible(cen, s, [&](std::int32_t h) { return std::size_t(h) == i; }))) continue;
      } else {
        if (!project(m.node_position(i), s) || !inside(poly, s)) continue;
        auto own = [&](std::int32_t h) {
          const auto c = m.shell_corners(std::size_t(h));
          for (int j = 0; j < m.shell_corner_count(std::size_t(h)); ++j)
            if (std::size_t(c[j]) == i) return true;
          return false;
        };
        if (visible_only && (!drawn_node[i] || !visible(m.node_position(i), s, own))) continue;
      }
      take[i] = 1;
    }
  });
  std::size_t n = 0;
  auto& out = elements ? sel.shells : sel.nodes;
  for (std::size_t i = 0; i < count; ++i)
    if (take[i]) { out.push_back(std::int32_t(i)); ++n; }
  auto dedupe = [](std::vector<std::int32_t>& v) { std::sort(v.begin(), v.end()); v.erase(std::unique(v.begin(), v.end()), v.end()); };
  dedupe(sel.nodes);
  dedupe(sel.shells);
  doc.set_selection(std::move(sel));
  return n;
}

}  // namespace tessera::app
