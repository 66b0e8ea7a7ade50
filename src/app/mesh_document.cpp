#include "tessera/app/mesh_document.hpp"

#include <algorithm>
#include <map>
#include <sstream>
#include <unordered_set>

#include "tessera/core/palette.hpp"
#include "tessera/core/status.hpp"
#include "tessera/fe/quality_json.hpp"

namespace tessera::app {

using nlohmann::json;

MeshDocument::MeshDocument(std::shared_ptr<fe::FeModel> model) : model_(std::move(model)) {}

void MeshDocument::release_gpu() {
  mesh_.reset();
  edges_.reset();
  overlay_.reset();
  dirty_ = true;
}

const fe::QualityAnalysis& MeshDocument::quality() {
  if (!analysis_) analysis_ = fe::analyze_quality(*model_, {.profile = rep_.profile});
  return *analysis_;
}

const fe::TopologyResult& MeshDocument::topology() {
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
  std::vector<Rgba> tri(tri_shell_.size());
  for (std::size_t t = 0; t < tri.size(); ++t) tri[t] = colors[std::size_t(tri_shell_[t])];
  if (!tri.empty()) mesh_->update_triangle_colors(tri);
  colors_dirty_ = false;
}

void MeshDocument::rebuild() {
  const fe::FeModel& m = *model_;
  const Bounds b = m.bounds();
  const glm::dvec3 origin = b.empty() ? glm::dvec3(0) : b.center();
  std::vector<glm::vec3> pos(m.node_count());
  for (std::size_t i = 0; i < pos.size(); ++i) pos[i] = glm::vec3(m.node_position(i) - origin);

  std::unordered_set<std::int64_t> hidden(rep_.hidden_parts.begin(), rep_.hidden_parts.end());
  std::unordered_set<std::int64_t> isolated(rep_.isolated_parts.begin(), rep_.isolated_parts.end());
  tri_shell_.clear();
  std::vector<std::uint32_t> tris;
  std::vector<glm::vec3> normals(pos.size(), glm::vec3(0));
  std::vector<glm::vec3> edge_pos;
  tris.reserve(m.shell_count() * 6);
  // Element edges, each once even where elements share it.
  std::vector<std::uint64_t> edge_keys;
  edge_keys.reserve(m.shell_count() * 4);
  for (std::size_t s = 0; s < m.shell_count(); ++s) {
    const auto part = m.shell_part(s);
    const auto pid = m.part(std::size_t(part)).id;
    if (hidden.count(pid) || (!isolated.empty() && !isolated.count(pid))) continue;
    const auto c = m.shell_corners(s);
    const int n = m.shell_corner_count(s);
    for (int t = 0; t + 2 < n; ++t) {  // quads split along corner 0-2
      std::uint32_t a = std::uint32_t(c[0]), bb = std::uint32_t(c[t + 1]), cc = std::uint32_t(c[t + 2]);
      tris.insert(tris.end(), {a, bb, cc});
      tri_shell_.push_back(std::int32_t(s));
      glm::vec3 fn = glm::cross(pos[bb] - pos[a], pos[cc] - pos[a]);
      normals[a] += fn; normals[bb] += fn; normals[cc] += fn;
    }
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
  if (!overlay_) overlay_ = std::make_unique<render::GpuLines>();
  overlay_->upload({.origin = origin, .positions = opos, .colors = ocol, .widths_px = owid});
  dirty_ = false;
}

void MeshDocument::draw(const render::Renderer& r, const render::FrameView& f) {
  if (!visible) return;
  if (dirty_ || !mesh_) rebuild();
  if (colors_dirty_) upload_colors();
  render::MeshStyle style;
  style.smooth = rep_.smooth;
  style.color_source = render::ColorSource::triangle;
  style.offset_for_lines = rep_.show_edges;
  r.draw(f, *mesh_, style);
  if (rep_.show_edges) r.draw(f, *edges_);
  r.draw(f, *overlay_);
}

namespace {
json rgba_json(Rgba c) { return json::array({red(c), green(c), blue(c), alpha(c)}); }
Rgba json_rgba(const json& j, Rgba fallback) {
  if (!j.is_array() || j.size() < 3) return fallback;
  return pack_rgba(j[0].get<std::uint8_t>(), j[1].get<std::uint8_t>(), j[2].get<std::uint8_t>(),
                   j.size() > 3 ? j[3].get<std::uint8_t>() : 255);
}
}  // namespace

const char* to_string(MeshColorBy c) {
  return c == MeshColorBy::part ? "part" : c == MeshColorBy::metric ? "metric" : "uniform";
}

json MeshDocument::settings() const {
  return {{"shading", rep_.smooth ? "smooth" : "flat"},
          {"edges", rep_.show_edges},
          {"color_by", to_string(rep_.color_by)},
          {"color", rgba_json(rep_.color)},
          {"edge_color", rgba_json(rep_.edge_color)},
          {"edge_width_px", rep_.edge_width_px},
          {"hidden_parts", rep_.hidden_parts},
          {"isolated_parts", rep_.isolated_parts},
          {"metric", fe::metric_name(rep_.metric)},
          {"range", rep_.range_lo && rep_.range_hi ? json{*rep_.range_lo, *rep_.range_hi} : json(nullptr)},
          {"highlight_failing", rep_.highlight_failing},
          {"warp_diagonals", rep_.warp_diagonals},
          {"boundary_edges", rep_.boundary_edges},
          {"nonmanifold_edges", rep_.nonmanifold_edges},
          {"quality_profile", fe::to_json(rep_.profile)}};
}

void MeshDocument::apply_settings(const json& s) {
  if (!s.is_object()) return;
  std::string shading = s.value("shading", rep_.smooth ? "smooth" : "flat");
  if (shading != "flat" && shading != "smooth")
    throw Error(StatusCode::invalid_input, "session: mesh \"shading\" must be \"flat\" or \"smooth\", got \"" + shading + "\"");
  rep_.smooth = shading == "smooth";
  rep_.show_edges = s.value("edges", rep_.show_edges);
  std::string by = s.value("color_by", std::string(to_string(rep_.color_by)));
  if (by == "part") rep_.color_by = MeshColorBy::part;
  else if (by == "uniform") rep_.color_by = MeshColorBy::uniform;
  else if (by == "metric") rep_.color_by = MeshColorBy::metric;
  else throw Error(StatusCode::invalid_input, "session: mesh \"color_by\" must be part, uniform or metric, got \"" + by + "\"");
  if (s.contains("metric")) {
    auto m = fe::metric_from_name(s["metric"].get<std::string>());
    if (!m) throw Error(StatusCode::invalid_input, "session: unknown quality metric \"" + s["metric"].get<std::string>() + "\"");
    rep_.metric = *m;
  }
  if (s.contains("range") && s["range"].is_array() && s["range"].size() == 2) {
    rep_.range_lo = s["range"][0].get<double>();
    rep_.range_hi = s["range"][1].get<double>();
  }
  rep_.highlight_failing = s.value("highlight_failing", rep_.highlight_failing);
  rep_.warp_diagonals = s.value("warp_diagonals", rep_.warp_diagonals);
  rep_.boundary_edges = s.value("boundary_edges", rep_.boundary_edges);
  rep_.nonmanifold_edges = s.value("nonmanifold_edges", rep_.nonmanifold_edges);
  if (s.contains("isolated_parts")) rep_.isolated_parts = s["isolated_parts"].get<std::vector<std::int64_t>>();
  if (s.contains("quality_profile")) rep_.profile = fe::quality_profile_from_json(s["quality_profile"], "session quality_profile");
  analysis_.reset();
  if (s.contains("color")) rep_.color = json_rgba(s["color"], rep_.color);
  if (s.contains("edge_color")) rep_.edge_color = json_rgba(s["edge_color"], rep_.edge_color);
  rep_.edge_width_px = s.value("edge_width_px", rep_.edge_width_px);
  if (s.contains("hidden_parts")) rep_.hidden_parts = s["hidden_parts"].get<std::vector<std::int64_t>>();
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
