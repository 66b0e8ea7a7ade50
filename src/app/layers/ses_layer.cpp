#include "tessera/app/layers/ses_layer.hpp"

#include <chrono>
#include <cmath>
#include <cstring>

#include "tessera/app/molecule_document.hpp"
#include "tessera/io/params_json.hpp"
#include "tessera/mol/selection/selection.hpp"

namespace tessera::app {

using nlohmann::json;

std::size_t ses_gpu_bytes(const mol::SesResult& s, bool cavities) {
  auto drawn = [&](std::uint32_t c) { return c < s.components.size() && (cavities || s.components[c].outer); };
  std::size_t bytes = 0;
  std::vector<std::uint8_t> sphere;
  for (const auto& c : s.convex) {
    if (c.atom >= sphere.size()) sphere.resize(c.atom + 1, 0);
    if (drawn(c.component) && !sphere[c.atom]) sphere[c.atom] = 1, bytes += sizeof(glm::vec4) + sizeof(Rgba);  // GpuSpheres
  }
  for (const auto& t : s.tori) bytes += drawn(t.component) ? render::GpuTori::bytes_per_instance : 0;
  for (const auto& c : s.concave)
    if (drawn(c.component)) bytes += render::GpuSphericalTriangles::bytes_per_instance + c.cutting_count * sizeof(glm::vec4);
  return bytes;
}

SesLayer::SesLayer(MoleculeDocument& doc) : Layer("ses"), doc_(doc) {}

std::string SesLayer::label() const { return "ses: " + rep_.selection; }

json SesLayer::settings() const {
  SesRepresentation r = rep_;
  r.visible = visible();
  json j = io::write_fields(ses_representation_fields, r);
  io::write_fields(mol::reduced_surface_fields, params_, j);
  j["type"] = "ses";
  return j;
}

void SesLayer::apply_settings(const json& j) {
  if (!j.is_object()) throw Error(StatusCode::invalid_input, "session: every representation must be an object");
  SesRepresentation r = rep_;
  r.visible = visible();
  mol::ReducedSurfaceParams p = params_;
  io::read_fields(ses_representation_fields, j, r, "session: ses");
  io::read_fields(mol::reduced_surface_fields, j, p, "session: ses");  // both read before either is kept
  if (r.selection != "all" && !r.selection.empty()) mol::Selection check(r.selection);  // report bad selections at load
  rep_ = std::move(r);
  params_ = p;
  set_visible(rep_.visible);
  touch();
}

const std::vector<std::uint32_t>& SesLayer::atoms() const { return doc_.require_selection(rep_.selection); }

std::uint64_t SesLayer::source_revision() const {
  const glm::dvec3 o = doc_.origin();
  std::uint64_t bits[3];
  std::memcpy(bits, &o, sizeof bits);
  return combine_revisions(combine_revisions(doc_.revision(), bits[0]), bits[1] ^ (bits[2] << 1));
}

void SesLayer::update_surface() {
  const auto* player = doc_.player();
  const std::uint64_t positions = player ? player->revision() : 0;
  json key = io::write_fields(mol::reduced_surface_fields, params_);
  key["selection"] = rep_.selection;
  const std::string settings = key.dump();
  if (positions == surface_positions_ && settings == surface_settings_) return;  // only the colours moved
  const auto& m = doc_.molecule();
  const auto pos = doc_.positions();
  const auto& sel = atoms();
  std::vector<glm::dvec4> spheres(sel.size());
  for (std::size_t k = 0; k < sel.size(); ++k) spheres[k] = glm::dvec4(glm::dvec3(pos[sel[k]]), m.radius[sel[k]]);
  const auto t0 = std::chrono::steady_clock::now();
  // The selection may depend on positions: a new atom set is a new surface, not an update.
  const bool same_atoms = settings == surface_settings_ && sel == surface_atoms_ && !rs_.atoms.empty();
  if (same_atoms) {
    const mol::RsUpdateResult u =
        mol::update_reduced_surface(rs_, spheres, params_, {.motion_threshold = rep_.motion_threshold});
    ++(u.rebuilt ? stats_.rebuilds : stats_.piecewise_updates);
    stats_.moved_atoms = u.moved_atoms;
    if (!u.status.ok()) rs_.status = u.status;
  } else {
    rs_ = mol::build_reduced_surface(spheres, params_);
    ++stats_.rebuilds;
    stats_.moved_atoms = int(sel.size());
  }
  ses_ = rs_.status.ok() ? mol::build_ses(rs_, {.max_threads = params_.max_threads}) : mol::SesResult{.status = rs_.status};
  stats_.build_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  ++stats_.surface_builds;
  surface_atoms_ = sel;
  surface_positions_ = positions;
  surface_settings_ = settings;
  stats_.atoms = sel.size();
  stats_.area = ses_.area;
  stats_.volume = ses_.volume;
  stats_.outer_area = ses_.outer_area;
  stats_.outer_volume = ses_.outer_volume;
  stats_.components = int(ses_.components.size());
  stats_.cavities = 0;
  for (const auto& c : ses_.components) stats_.cavities += !c.outer;
  stats_.convex = ses_.convex.size();
  stats_.tori = ses_.tori.size();
  stats_.concave = ses_.concave.size();
  stats_.singular = ses_.singular;
  stats_.status = ses_.status;
}

void SesLayer::build(LayerBatches& out) {
  update_surface();
  if (!ses_.status.ok()) return;
  const auto& m = doc_.molecule();
  const auto colors = mol::color_atoms(m, {.scheme = rep_.color, .uniform = rep_.uniform_color, .per_atom = doc_.per_atom_values()});
  auto color_of = [&](std::uint32_t k) { return colors[surface_atoms_[k]]; };
  auto drawn = [&](std::uint32_t component) {
    return component < ses_.components.size() && (rep_.show_cavities || ses_.components[component].outer);
  };
  const glm::dvec3 origin = doc_.origin();
  auto rel = [&](const glm::dvec3& p) { return glm::vec3(p - origin); };

  SphereData& s = out.spheres.emplace_back();
  s.origin = origin;
  std::vector<std::uint8_t> seen(rs_.atoms.size(), 0);
  for (const auto& c : ses_.convex) {
    if (!drawn(c.component) || seen[c.atom]) continue;  // an atom lining two components: one sphere
    seen[c.atom] = 1;
    s.center_radius.push_back(glm::vec4(rel(glm::dvec3(rs_.atoms[c.atom])), float(rs_.atoms[c.atom].w)));
    s.colors.push_back(color_of(c.atom));
  }

  TorusData& t = out.tori.emplace_back();
  t.origin = origin;
  for (const auto& p : ses_.tori) {
    if (!drawn(p.component)) continue;
    t.center_major.push_back(glm::vec4(rel(p.center), float(p.major_radius)));
    t.axis_minor.push_back(glm::vec4(glm::vec3(p.axis), float(p.minor_radius)));
    t.visibility.push_back(glm::vec4(rel(p.visibility_center), float(p.visibility_radius)));
    t.wedge_start.push_back(glm::vec3(p.start_dir));
    t.wedge_end.push_back(glm::vec3(p.end_dir));
    t.full_revolution.push_back(p.sweep >= 2 * M_PI * (1 - 1e-12));
    t.colors.push_back(color_of(p.atoms[0]));
    t.colors.push_back(color_of(p.atoms[1]));
  }

  SphericalTriangleData& tri = out.triangles.emplace_back();
  tri.origin = origin;
  for (const auto& c : ses_.concave) {
    if (!drawn(c.component)) continue;
    tri.probe.push_back(glm::vec4(rel(c.probe), float(rs_.probe_radius)));
    for (int k = 0; k < 3; ++k) {
      tri.vertices.push_back(rel(c.vertices[k]));
      tri.colors.push_back(color_of(c.atoms[k]));
    }
    tri.cutting_range.push_back(glm::uvec2(std::uint32_t(tri.cutting_probes.size()), c.cutting_count));
    for (std::uint32_t q = 0; q < c.cutting_count; ++q) {
      const glm::dvec4& probe = ses_.cutting_probes[c.cutting_begin + q];
      tri.cutting_probes.push_back(glm::vec4(rel(glm::dvec3(probe)), float(probe.w)));
    }
  }
  stats_.gpu_bytes = ses_gpu_bytes(ses_, rep_.show_cavities);
}

}  // namespace tessera::app
