#include "tessera/app/mesh_document.hpp"

#include <algorithm>
#include <map>
#include <sstream>
#include <unordered_set>

#include "tessera/core/palette.hpp"
#include "tessera/core/status.hpp"

namespace tessera::app {

using nlohmann::json;

MeshDocument::MeshDocument(std::shared_ptr<fe::FeModel> model) : model_(std::move(model)) {}

void MeshDocument::release_gpu() {
  mesh_.reset();
  edges_.reset();
  dirty_ = true;
}

void MeshDocument::rebuild() {
  const fe::FeModel& m = *model_;
  const Bounds b = m.bounds();
  const glm::dvec3 origin = b.empty() ? glm::dvec3(0) : b.center();
  std::vector<glm::vec3> pos(m.node_count());
  for (std::size_t i = 0; i < pos.size(); ++i) pos[i] = glm::vec3(m.node_position(i) - origin);

  std::unordered_set<std::int64_t> hidden(rep_.hidden_parts.begin(), rep_.hidden_parts.end());
  std::vector<std::uint32_t> tris;
  std::vector<Rgba> tri_colors;
  std::vector<glm::vec3> normals(pos.size(), glm::vec3(0));
  std::vector<glm::vec3> edge_pos;
  tris.reserve(m.shell_count() * 6);
  // Element edges, each once even where elements share it.
  std::vector<std::uint64_t> edge_keys;
  edge_keys.reserve(m.shell_count() * 4);
  for (std::size_t s = 0; s < m.shell_count(); ++s) {
    const auto part = m.shell_part(s);
    if (!hidden.empty() && hidden.count(m.part(std::size_t(part)).id)) continue;
    const auto c = m.shell_corners(s);
    const int n = m.shell_corner_count(s);
    const Rgba col = rep_.color_by == MeshColorBy::part ? categorical_color(std::size_t(part)) : rep_.color;
    for (int t = 0; t + 2 < n; ++t) {  // quads split along corner 0-2
      std::uint32_t a = std::uint32_t(c[0]), bb = std::uint32_t(c[t + 1]), cc = std::uint32_t(c[t + 2]);
      tris.insert(tris.end(), {a, bb, cc});
      tri_colors.push_back(col);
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
  mesh_->upload({.origin = origin, .positions = pos, .normals = normals, .triangles = tris, .triangle_colors = tri_colors});
  if (!edges_) edges_ = std::make_unique<render::GpuLines>();
  std::vector<Rgba> ecol(edge_keys.size(), rep_.edge_color);
  std::vector<float> ewid(edge_keys.size(), rep_.edge_width_px);
  edges_->upload({.origin = origin, .positions = edge_pos, .colors = ecol, .widths_px = ewid});
  dirty_ = false;
}

void MeshDocument::draw(const render::Renderer& r, const render::FrameView& f) {
  if (!visible) return;
  if (dirty_ || !mesh_) rebuild();
  render::MeshStyle style;
  style.smooth = rep_.smooth;
  style.color_source = render::ColorSource::triangle;
  style.offset_for_lines = rep_.show_edges;
  r.draw(f, *mesh_, style);
  if (rep_.show_edges) r.draw(f, *edges_);
}

namespace {
json rgba_json(Rgba c) { return json::array({red(c), green(c), blue(c), alpha(c)}); }
Rgba json_rgba(const json& j, Rgba fallback) {
  if (!j.is_array() || j.size() < 3) return fallback;
  return pack_rgba(j[0].get<std::uint8_t>(), j[1].get<std::uint8_t>(), j[2].get<std::uint8_t>(),
                   j.size() > 3 ? j[3].get<std::uint8_t>() : 255);
}
}  // namespace

json MeshDocument::settings() const {
  return {{"shading", rep_.smooth ? "smooth" : "flat"},
          {"edges", rep_.show_edges},
          {"color_by", rep_.color_by == MeshColorBy::part ? "part" : "uniform"},
          {"color", rgba_json(rep_.color)},
          {"edge_color", rgba_json(rep_.edge_color)},
          {"edge_width_px", rep_.edge_width_px},
          {"hidden_parts", rep_.hidden_parts}};
}

void MeshDocument::apply_settings(const json& s) {
  if (!s.is_object()) return;
  std::string shading = s.value("shading", rep_.smooth ? "smooth" : "flat");
  if (shading != "flat" && shading != "smooth")
    throw Error(StatusCode::invalid_input, "session: mesh \"shading\" must be \"flat\" or \"smooth\", got \"" + shading + "\"");
  rep_.smooth = shading == "smooth";
  rep_.show_edges = s.value("edges", rep_.show_edges);
  std::string by = s.value("color_by", rep_.color_by == MeshColorBy::part ? "part" : "uniform");
  if (by != "part" && by != "uniform")
    throw Error(StatusCode::invalid_input, "session: mesh \"color_by\" must be \"part\" or \"uniform\", got \"" + by + "\"");
  rep_.color_by = by == "part" ? MeshColorBy::part : MeshColorBy::uniform;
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
