#include "tessera/app/mesh_document.hpp"

#include <algorithm>
#include <map>
#include <sstream>
#include <unordered_set>

#include "tessera/core/palette.hpp"
#include "tessera/core/parallel.hpp"
#include "tessera/core/status.hpp"
#include "tessera/io/fe/quality_json.hpp"
#include "tessera/io/params_json.hpp"

namespace tessera::app {

using nlohmann::json;

MeshDocument::MeshDocument(std::shared_ptr<fe::FeModel> model)
    : model_(std::move(model)), built_revision_(model_->revision()), saved_revision_(model_->revision()) {}

void MeshDocument::sync() {
  if (model_->revision() == built_revision_) return;
  built_revision_ = model_->revision();
  mark_dirty();
}

io::FeWriteResult MeshDocument::save(const std::filesystem::path& target) {
  auto r = io::write_fe_model(*model_, target);
  path = std::filesystem::absolute(target);
  saved_revision_ = model_->revision();
  return r;
}

void MeshDocument::release_gpu() {
  mesh_.reset();
  edges_.reset();
  overlay_.reset();
  dirty_ = true;
}

const fe::QualityAnalysis& MeshDocument::quality() {
  sync();
  if (!analysis_) analysis_ = fe::analyze_quality(*model_, {.profile = rep_.profile});
  return *analysis_;
}

const fe::TopologyResult& MeshDocument::topology() {
  sync();
  if (!topology_) topology_ = fe::analyze_topology(*model_, {.collect_loops = false});
  return *topology_;
}

fe::QualityColorParams MeshDocument::color_params() const {
  auto p = fe::default_color_params(rep_.metric);
  if (rep_.range_lo) p.lo = *rep_.range_lo;
  if (rep_.range_hi) p.hi = *rep_.range_hi;
  return p;
}

std::vector<Rgba> MeshDocument::element_colors() {
  const fe::FeModel& m = *model_;
  std::vector<Rgba> out(m.shell_count(), rep_.color);
  if (rep_.color_by == MeshColorBy::part) {
    for (std::size_t s = 0; s < out.size(); ++s) out[s] = categorical_color(std::size_t(m.shell_part(s)));
  } else if (rep_.color_by == MeshColorBy::metric) {
    const auto& q = quality();
    auto p = color_params();
    if (rep_.highlight_failing) {
      p.hard_fail = q.quality.field.hard_fail.data();
      p.fail_mask = fe::metric_bit(rep_.metric);
    }
    fe::quality_colors(q.quality.field[rep_.metric], p, out);
  }
  return out;
}

void MeshDocument::upload_colors() {
  auto colors = element_colors();
  for (auto sh : selection_.shells) colors[std::size_t(sh)] = pack_rgba(0, 230, 255);
  std::vector<Rgba> tri(tri_shell_.size());
  for (std::size_t t = 0; t < tri.size(); ++t) tri[t] = colors[std::size_t(tri_shell_[t])];
  if (!tri.empty()) mesh_->update_triangle_colors(tri);
  colors_dirty_ = false;
}

void MeshDocument::triangulate() {
  const fe::FeModel& m = *model_;
  std::unordered_set<std::int64_t> hidden(rep_.hidden_parts.begin(), rep_.hidden_parts.end());
  std::unordered_set<std::int64_t> isolated(rep_.isolated_parts.begin(), rep_.isolated_parts.end());
  tri_shell_.clear();
  drawn_tris_.clear();
  drawn_tris_.reserve(m.shell_count() * 6);
  for (std::size_t s = 0; s < m.shell_count(); ++s) {
    const auto pid = m.part(std::size_t(m.shell_part(s))).id;
    if (hidden.count(pid) || (!isolated.empty() && !isolated.count(pid))) continue;
    const auto c = m.shell_corners(s);
    for (int t = 0; t + 2 < m.shell_corner_count(s); ++t) {  // quads split along corner 0-2
      drawn_tris_.insert(drawn_tris_.end(), {std::uint32_t(c[0]), std::uint32_t(c[t + 1]), std::uint32_t(c[t + 2])});
      tri_shell_.push_back(std::int32_t(s));
    }
  }
  bvh_.reset();
}

void MeshDocument::rebuild() {
  const fe::FeModel& m = *model_;
  const Bounds b = m.bounds();
  const glm::dvec3 origin = b.empty() ? glm::dvec3(0) : b.center();
  std::vector<glm::vec3> pos(m.node_count());
  for (std::size_t i = 0; i < pos.size(); ++i) pos[i] = glm::vec3(m.node_position(i) - origin);

  triangulate();
  const std::vector<std::uint32_t>& tris = drawn_tris_;
  std::vector<glm::vec3> normals(pos.size(), glm::vec3(0));
  for (std::size_t t = 0; t < tris.size(); t += 3) {
    glm::vec3 fn = glm::cross(pos[tris[t + 1]] - pos[tris[t]], pos[tris[t + 2]] - pos[tris[t]]);
    for (int k = 0; k < 3; ++k) normals[tris[t + k]] += fn;
  }
  // Element edges, each once even where elements share it.
  std::vector<glm::vec3> edge_pos;
  std::vector<std::uint64_t> edge_keys;
  edge_keys.reserve(m.shell_count() * 4);
  for (std::size_t i = 0; i < tri_shell_.size(); ++i) {
    if (i > 0 && tri_shell_[i] == tri_shell_[i - 1]) continue;  // the second triangle of a quad
    const auto s = std::size_t(tri_shell_[i]);
    const auto c = m.shell_corners(s);
    const int n = m.shell_corner_count(s);
    for (int k = 0; k < n; ++k) {
      std::uint32_t u = std::uint32_t(c[k]), v = std::uint32_t(c[(k + 1) % n]);
      edge_keys.push_back((std::uint64_t(std::min(u, v)) << 32) | std::max(u, v));
    }
  }
  for (auto& nrm : normals) {
    float l = glm::length(nrm);
    nrm = l > 0 ? nrm / l : glm::vec3(0, 0, 1);
  }
  std::sort(edge_keys.begin(), edge_keys.end());
  edge_keys.erase(std::unique(edge_keys.begin(), edge_keys.end()), edge_keys.end());
  edge_pos.reserve(edge_keys.size() * 2);
  for (auto k : edge_keys) {
    edge_pos.push_back(pos[k >> 32]);
    edge_pos.push_back(pos[k & 0xffffffffu]);
  }
  if (!mesh_) mesh_ = std::make_unique<render::GpuMesh>();
  mesh_->upload({.origin = origin, .positions = pos, .normals = normals, .triangles = tris});
  upload_colors();
  if (!edges_) edges_ = std::make_unique<render::GpuLines>();
  std::vector<Rgba> ecol(edge_keys.size(), rep_.edge_color);
  std::vector<float> ewid(edge_keys.size(), rep_.edge_width_px);
  edges_->upload({.origin = origin, .positions = edge_pos, .colors = ecol, .widths_px = ewid});

  // Overlays: boundary and T-joint edges, and the warped-quad diagonals of Fig. 2.11.
  std::vector<glm::vec3> opos;
  std::vector<Rgba> ocol;
  std::vector<float> owid;
  auto add = [&](std::int32_t a, std::int32_t b, Rgba c, float w) {
    opos.push_back(pos[std::size_t(a)]);
    opos.push_back(pos[std::size_t(b)]);
    ocol.push_back(c);
    owid.push_back(w);
  };
  if (rep_.boundary_edges)
    for (const auto& e : topology().boundary_edges) add(e[0], e[1], pack_rgba(255, 140, 0), 3.0f);
  if (rep_.nonmanifold_edges)
    for (const auto& e : topology().nonmanifold_edge_list) add(e[0], e[1], pack_rgba(220, 0, 220), 3.0f);
  if (rep_.warp_diagonals) {
    auto color = [](fe::WarpSeverity s) { return s == fe::WarpSeverity::beyond_limit ? pack_rgba(230, 20, 20) : pack_rgba(255, 220, 0); };
    for (const auto& h : quality().warped) {
      add(h.thick.nodes[0], h.thick.nodes[1], color(h.thick.severity), 3.5f);
      add(h.thin.nodes[0], h.thin.nodes[1], color(h.thin.severity), 1.5f);
    }
  }
  // Selected nodes as small spheres, a fifth of the mean element edge.
  double edge_sum = 0;
  for (std::size_t i = 0; i + 1 < edge_pos.size(); i += 2) edge_sum += glm::length(edge_pos[i + 1] - edge_pos[i]);
  node_marker_radius_ = edge_pos.empty() ? 1.0f : float(0.2 * edge_sum / double(edge_pos.size() / 2));
  std::vector<glm::vec4> markers;
  std::vector<Rgba> marker_col;
  for (auto n : selection_.nodes) {
    markers.emplace_back(pos[std::size_t(n)], node_marker_radius_);
    marker_col.push_back(pack_rgba(0, 200, 255));
  }
  if (!selected_nodes_) selected_nodes_ = std::make_unique<render::GpuSpheres>();
  selected_nodes_->upload({.origin = origin, .center_radius = markers, .colors = marker_col});
  if (!overlay_) overlay_ = std::make_unique<render::GpuLines>();
  overlay_->upload({.origin = origin, .positions = opos, .colors = ocol, .widths_px = owid});
  dirty_ = false;
}

void MeshDocument::draw(const render::Renderer& r, const render::FrameView& f) {
  if (!visible) return;
  sync();
  if (dirty_ || !mesh_) rebuild();
  if (colors_dirty_) upload_colors();
  render::MeshStyle style;
  style.smooth = rep_.smooth;
  style.color_source = render::ColorSource::triangle;
  style.offset_for_lines = rep_.show_edges;
  r.draw(f, *mesh_, style);
  if (rep_.show_edges) r.draw(f, *edges_);
  r.draw(f, *overlay_);
  if (selected_nodes_->count()) r.draw(f, *selected_nodes_, {});
}

std::optional<MeshPick> MeshDocument::pick(const glm::dvec3& o, const glm::dvec3& d) {
  sync();
  if (dirty_ || drawn_tris_.empty()) triangulate();  // CPU only: picking works without a GL context
  if (!bvh_) bvh_ = std::make_unique<TriangleBvh>(model_->node_positions(), drawn_tris_);
  auto hit = bvh_->intersect(o, d);
  if (!hit) return std::nullopt;
  MeshPick p;
  p.shell = tri_shell_[hit->triangle];
  p.point = hit->point;
  double best = 1e300;
  const auto c = model_->shell_corners(std::size_t(p.shell));
  for (int k = 0; k < model_->shell_corner_count(std::size_t(p.shell)); ++k) {
    double dist = glm::length(model_->node_position(std::size_t(c[k])) - hit->point);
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

std::size_t MeshDocument::select_in_polygon(std::span<const glm::dvec2> poly, const glm::dmat4& vp, bool elements, bool add,
                                            bool visible_only) {
  sync();
  if (!add) { selection_.nodes.clear(); selection_.shells.clear(); }
  if (poly.size() < 3) return 0;
  // Visibility: a ray from the near plane through the point; anything drawn in front of it, other
  // than the element itself (or one the node is a corner of), hides it. Embree holds floats, so
  // "in front" allows a small fraction of the model size.
  std::vector<std::uint8_t> drawn_shell, drawn_node;
  double tol = 0;
  glm::dmat4 inv(1.0);
  if (visible_only) {
    inv = glm::inverse(vp);
    if (dirty_ || drawn_tris_.empty()) triangulate();
    if (!bvh_) bvh_ = std::make_unique<TriangleBvh>(model_->node_positions(), drawn_tris_);
    drawn_shell.assign(model_->shell_count(), 0);
    drawn_node.assign(model_->node_count(), 0);
    for (auto t : tri_shell_) drawn_shell[std::size_t(t)] = 1;
    for (std::size_t e = 0; e < drawn_shell.size(); ++e)
      if (drawn_shell[e]) {
        const auto c = model_->shell_corners(e);
        for (int k = 0; k < model_->shell_corner_count(e); ++k) drawn_node[std::size_t(c[k])] = 1;
      }
    const Bounds b = model_->bounds();
    tol = 1e-4 * (b.empty() ? 1.0 : glm::length(b.hi - b.lo));
  }
  auto visible = [&](const glm::dvec3& w, const glm::dvec2& ndc, auto&& is_own) {
    glm::dvec4 n = inv * glm::dvec4(ndc, -1.0, 1.0);
    const glm::dvec3 from = glm::dvec3(n) / n.w;
    const double dist = glm::length(w - from);
    if (dist <= tol) return true;
    auto hit = bvh_->intersect(from, (w - from) / dist, dist - tol);
    return !hit || is_own(tri_shell_[hit->triangle]);
  };
  auto project = [&](const glm::dvec3& w, glm::dvec2& out) {
    glm::dvec4 c = vp * glm::dvec4(w, 1.0);
    if (c.w <= 0) return false;
    out = glm::dvec2(c) / c.w;
    return true;
  };
  std::size_t n = 0;
  const auto& m = *model_;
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
        if (visible_only && (!drawn_shell[i] || !visible(cen, s, [&](std::int32_t h) { return std::size_t(h) == i; }))) continue;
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
  auto& out = elements ? selection_.shells : selection_.nodes;
  for (std::size_t i = 0; i < count; ++i)
    if (take[i]) { out.push_back(std::int32_t(i)); ++n; }
  auto dedupe = [](std::vector<std::int32_t>& v) { std::sort(v.begin(), v.end()); v.erase(std::unique(v.begin(), v.end()), v.end()); };
  dedupe(selection_.nodes);
  dedupe(selection_.shells);
  dirty_ = true;  // markers and highlight colours
  return n;
}

void MeshDocument::clear_selection() {
  selection_.nodes.clear();
  selection_.shells.clear();
  dirty_ = true;
}

json MeshDocument::settings() const {
  json s = io::write_fields(mesh_representation_fields, rep_);
  s["quality_profile"] = fe::to_json(rep_.profile);
  return s;
}

void MeshDocument::apply_settings(const json& s) {
  if (!s.is_object()) return;
  MeshRepresentation rep = rep_;
  io::read_fields(mesh_representation_fields, s, rep, "session: mesh");
  if (auto r = s.find("range"); r != s.end() && r->is_array() && r->size() == 2) {  // sessions before range_lo/range_hi
    rep.range_lo = (*r)[0].get<double>();
    rep.range_hi = (*r)[1].get<double>();
  }
  if (s.contains("quality_profile")) rep.profile = fe::quality_profile_from_json(s["quality_profile"], "session quality_profile");
  rep_ = std::move(rep);
  analysis_.reset();
  dirty_ = true;
}

std::string MeshDocument::summary() const {
  const fe::FeModel& m = *model_;
  std::size_t quads = 0;
  for (std::size_t s = 0; s < m.shell_count(); ++s) quads += m.shell_corner_count(s) == 4;
  Bounds b = m.bounds();
  std::ostringstream o;
  o << m.node_count() << " nodes, " << m.shell_count() << " shells (" << quads << " quads, "
    << m.shell_count() - quads << " triangles), " << m.part_count() << " parts";
  if (!b.empty())
    o << ", bounds [" << b.lo.x << " " << b.lo.y << " " << b.lo.z << "] .. [" << b.hi.x << " " << b.hi.y << " " << b.hi.z << "]";
  return o.str();
}

}  // namespace tessera::app
