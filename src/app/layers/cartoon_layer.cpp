#include "tessera/app/layers/cartoon_layer.hpp"

#include <chrono>
#include <cstring>
#include <functional>

#include "tessera/app/layers/cartoon_colors.hpp"
#include "tessera/app/molecule_document.hpp"
#include "tessera/io/params_json.hpp"
#include "tessera/mol/structure/secondary_structure.hpp"

namespace tessera::app {

using nlohmann::json;

CartoonLayer::CartoonLayer(MoleculeDocument& doc) : Layer("cartoon"), doc_(doc) {}

std::string CartoonLayer::label() const { return std::string("cartoon: ") + to_string(rep_.color); }

json CartoonLayer::settings() const {
  CartoonRepresentation r = rep_;
  r.visible = visible();
  json j = io::write_fields(cartoon_representation_fields, r);
  io::write_fields(mol::cartoon_fields, params_, j);
  j["type"] = "cartoon";
  return j;
}

void CartoonLayer::apply_settings(const json& j) {
  if (!j.is_object()) throw Error(StatusCode::invalid_input, "session: every representation must be an object");
  CartoonRepresentation r = rep_;
  r.visible = visible();
  mol::CartoonParams p = params_;
  io::read_fields(cartoon_representation_fields, j, r, "session: cartoon");
  io::read_fields(mol::cartoon_fields, j, p, "session: cartoon");  // both read before either is kept
  rep_ = r;
  params_ = p;
  set_visible(rep_.visible);
  touch();
}

const std::vector<std::uint32_t>& CartoonLayer::atoms() const { return doc_.require_selection("protein or nucleic"); }

std::span<const mol::SecondaryStructure> CartoonLayer::secondary_structure() {
  const auto* player = doc_.player();
  if (!rep_.recompute_per_frame || !player) return {};  // build_cartoon reads mol.residues[].ss
  // Make-whole changes distances across the box, another trajectory other frames: either empties
  // the cache. The alignment is a rigid motion and leaves DSSP as it was.
  const std::uint64_t context = combine_revisions(std::hash<std::string>{}(player->path().string()),
                                                  (player->make_whole() ? 1u : 0u) + 2 * player->frame_count());
  if (context != ss_context_) {
    ss_cache_.clear();
    ss_context_ = context;
  }
  return ss_cache_.require(player->frame(), [&] {
    auto r = mol::compute_dssp(doc_.molecule(), doc_.positions());
    return r.status.ok() ? std::move(r.per_residue) : std::vector<mol::SecondaryStructure>{};
  });
}

std::uint64_t CartoonLayer::source_revision() const {
  // The frame (and per-atom values) and the batch origin; other layers' settings leave it alone.
  const glm::dvec3 o = doc_.origin();
  std::uint64_t bits[3];
  std::memcpy(bits, &o, sizeof bits);
  return combine_revisions(combine_revisions(doc_.revision(), bits[0]), bits[1] ^ (bits[2] << 1));
}

void CartoonLayer::build_geometry() {
  const auto* player = doc_.player();
  const std::uint64_t positions = player ? player->revision() : 0;
  json key = io::write_fields(mol::cartoon_fields, params_);
  key["recompute_per_frame"] = rep_.recompute_per_frame;
  const std::string settings = key.dump();
  if (positions == geometry_positions_ && settings == geometry_settings_) return;  // only the colours moved
  const auto ss = secondary_structure();
  const auto t0 = std::chrono::steady_clock::now();
  if (!topology_) topology_ = mol::build_cartoon_topology(doc_.molecule());
  mol::build_cartoon_into(result_, doc_.molecule(), *topology_, doc_.positions(), ss, params_);
  const mol::CartoonResult& r = result_;
  stats_.build_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  ++stats_.geometry_builds;
  stats_.pieces = r.pieces;
  stats_.chain_breaks = r.chain_breaks;
  stats_.flips_corrected = r.flips_corrected;
  stats_.residues_drawn = r.residues_drawn;
  stats_.residues_skipped = r.residues_skipped;
  stats_.triangle_count = r.geometry.triangles.size() / 3;
  stats_.status = r.status;
  geometry_positions_ = positions;
  geometry_settings_ = settings;
}

void CartoonLayer::build(LayerBatches& out) {
  build_geometry();
  const mol::CartoonGeometry& g = result_.geometry;
  if (g.triangles.empty()) return;
  const auto residue_colors = cartoon_residue_colors(doc_.molecule(), rep_, secondary_structure(), doc_.per_atom_values());
  MeshData& mesh = out.meshes.emplace_back();
  mesh.origin = doc_.origin();
  const glm::vec3 o(mesh.origin);
  mesh.positions.resize(g.positions.size());
  for (std::size_t v = 0; v < g.positions.size(); ++v) mesh.positions[v] = g.positions[v] - o;
  mesh.normals = g.normals;
  mesh.triangles = g.triangles;
  mesh.vertex_colors.assign(g.positions.size(), rep_.uniform_color);
  if (g.vertex_residue.size() == g.positions.size())
    for (std::size_t v = 0; v < g.positions.size(); ++v)
      if (g.vertex_residue[v] < residue_colors.size()) mesh.vertex_colors[v] = residue_colors[g.vertex_residue[v]];
  mesh.style.smooth = true;  // the library's normals round the tubes and the helix edges
  mesh.style.color_source = render::ColorSource::vertex;
  mesh.style.offset_for_lines = false;  // no edge overlay on a cartoon
}

}  // namespace tessera::app
