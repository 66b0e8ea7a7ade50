#include "tessera/app/layers/surface_layer.hpp"

#include "tessera/app/mesh_document.hpp"
#include "tessera/core/palette.hpp"
#include "tessera/core/status.hpp"
#include "tessera/io/params_json.hpp"

namespace tessera::app {

using nlohmann::json;

json SurfaceLayer::settings() const { return io::write_fields(mesh_representation_fields, rep_); }

void SurfaceLayer::apply_settings(const json& s) {
  if (!s.is_object()) return;
  json own = s;
  if (own.value("color_by", "") == "metric") own.erase("color_by");  // shows the quality layer; the document sees to that
  MeshRepresentation rep = rep_;
  io::read_fields(mesh_representation_fields, own, rep, "session: mesh");
  rep_ = rep;
  touch();
}

std::vector<Rgba> SurfaceLayer::element_colors() const {
  const fe::FeModel& m = doc_.model();
  std::vector<Rgba> out(m.shell_count(), rep_.color);
  if (rep_.color_by == MeshColorBy::part)
    for (std::size_t s = 0; s < out.size(); ++s) out[s] = categorical_color(std::size_t(m.shell_part(s)));
  return out;
}

std::uint64_t SurfaceLayer::source_revision() const {
  // The colours may come from the quality layer: any change in the stack counts.
  return combine_revisions(doc_.revision(), const_cast<MeshDocument&>(doc_).layers().revision());
}

void SurfaceLayer::build(LayerBatches& out) {
  const fe::MeshGeometry& g = doc_.require_geometry();
  const glm::dvec3 origin = doc_.origin();
  auto colors = doc_.element_colors();
  for (auto sh : doc_.selection().shells) colors[std::size_t(sh)] = pack_rgba(0, 230, 255);

  MeshData& mesh = out.meshes.emplace_back();
  mesh.origin = origin;
  mesh.positions = g.positions;
  mesh.normals = g.normals;
  mesh.triangles = g.triangles;
  mesh.triangle_colors.resize(g.triangle_shells.size());
  for (std::size_t t = 0; t < g.triangle_shells.size(); ++t) mesh.triangle_colors[t] = colors[std::size_t(g.triangle_shells[t])];
  mesh.style.smooth = rep_.smooth;
  mesh.style.color_source = render::ColorSource::triangle;
  mesh.style.offset_for_lines = rep_.show_edges;

  if (rep_.show_edges) {
    LineData& edges = out.lines.emplace_back();
    edges.origin = origin;
    edges.positions.reserve(g.edges.size() * 2);
    for (const auto& e : g.edges) edges.add(g.positions[e[0]], g.positions[e[1]], rep_.edge_color, rep_.edge_width_px);
  }
  const auto& nodes = doc_.selection().nodes;
  if (!nodes.empty()) {
    SphereData& markers = out.spheres.emplace_back();  // a fifth of the mean element edge
    markers.origin = origin;
    const float r = g.mean_edge_length > 0 ? float(0.2 * g.mean_edge_length) : 1.0f;
    for (auto n : nodes) {
      markers.center_radius.emplace_back(g.positions[std::size_t(n)], r);
      markers.colors.push_back(pack_rgba(0, 200, 255));
    }
  }
}

}  // namespace tessera::app
