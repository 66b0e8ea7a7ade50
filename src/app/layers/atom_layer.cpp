#include "tessera/app/layers/atom_layer.hpp"

#include <algorithm>

#include "tessera/app/molecule_document.hpp"
#include "tessera/core/status.hpp"
#include "tessera/io/params_json.hpp"
#include "tessera/mol/selection/selection.hpp"

namespace tessera::app {

using nlohmann::json;

AtomLayer::AtomLayer(MoleculeDocument& doc, AtomStyle style) : Layer(to_string(style)), doc_(doc) { rep_.style = style; }

std::string AtomLayer::label() const { return std::string(to_string(rep_.style)) + ": " + rep_.selection; }

json AtomLayer::settings() const {
  AtomRepresentation r = rep_;
  r.visible = visible();
  return io::write_fields(atom_representation_fields, r);
}

void AtomLayer::apply_settings(const json& j) {
  if (!j.is_object()) throw Error(StatusCode::invalid_input, "session: every representation must be an object");
  AtomRepresentation r = rep_;
  r.visible = visible();
  io::read_fields(atom_representation_fields, j, r, "session: representation");
  if (r.selection != "all" && !r.selection.empty()) mol::Selection check(r.selection);  // report bad selections at load
  rep_ = std::move(r);
  set_visible(rep_.visible);
  touch();
}

const std::vector<std::uint32_t>& AtomLayer::atoms() const { return doc_.require_selection(rep_.selection); }

std::uint64_t AtomLayer::source_revision() const { return combine_revisions(doc_.revision(), doc_.layers().revision()); }

void AtomLayer::build(LayerBatches& out) {
  const auto& m = doc_.molecule();
  const glm::dvec3 origin = doc_.origin();
  const auto pos = doc_.positions();
  auto rel = [&](std::uint32_t i) { return glm::vec3(glm::dvec3(pos[i]) - origin); };
  const auto& atoms = this->atoms();
  const AtomRepresentation& rep = rep_;
  // Scalar schemes span the range of the atoms this layer shows (RMSF of the protein is not
  // drowned by the waters' large values).
  float lo = 0, hi = 0;
  const std::vector<float>* scalar = rep.color == mol::ColorScheme::per_atom ? &doc_.per_atom_values()
                                   : rep.color == mol::ColorScheme::b_factor ? &m.b_factor : nullptr;
  if (scalar && scalar->size() == m.atom_count() && !atoms.empty()) {
    lo = hi = (*scalar)[atoms[0]];
    for (auto i : atoms) { lo = std::min(lo, (*scalar)[i]); hi = std::max(hi, (*scalar)[i]); }
    if (hi <= lo) hi = lo + 1.0f;
  }
  auto colors = mol::color_atoms(m, {.scheme = rep.color, .uniform = rep.uniform_color, .per_atom = doc_.per_atom_values(),
                                     .range_min = lo, .range_max = hi});
  std::vector<std::uint8_t> in(m.atom_count(), 0);
  for (auto i : atoms) in[i] = 1;
  if (rep.style != AtomStyle::lines) {
    SphereData& s = out.spheres.emplace_back();
    s.origin = origin;
    s.center_radius.resize(atoms.size());
    s.colors.resize(atoms.size());
    for (std::size_t k = 0; k < atoms.size(); ++k) {
      const auto i = atoms[k];
      float r = m.radius[i] * rep.radius_scale;
      if (rep.style == AtomStyle::sas) r = m.radius[i] + rep.probe_radius;
      if (rep.style == AtomStyle::stick) r = rep.bond_radius;
      if (rep.style == AtomStyle::ball_and_stick) r = m.radius[i] * rep.ball_scale * rep.radius_scale;
      s.center_radius[k] = glm::vec4(rel(i), r);
      s.colors[k] = colors[i];
    }
  }
  if (rep.style == AtomStyle::lines) {
    LineData& l = out.lines.emplace_back();  // each bond in two halves, one per atom colour
    l.origin = origin;
    l.min_contrast = 3.0f;  // white hydrogens and grey carbons vanished on the white background
    for (const auto& bond : m.bonds) {
      if (!in[bond.a] || !in[bond.b]) continue;
      const glm::vec3 pa = rel(bond.a), pb = rel(bond.b), mid = 0.5f * (pa + pb);
      l.add(pa, mid, colors[bond.a], 1.5f);
      l.add(mid, pb, colors[bond.b], 1.5f);
    }
  } else if (rep.style == AtomStyle::stick || rep.style == AtomStyle::ball_and_stick) {
    CylinderData& c = out.cylinders.emplace_back();
    c.origin = origin;
    const float radius = rep.style == AtomStyle::stick ? rep.bond_radius : rep.bond_radius * 0.75f;
    for (const auto& bond : m.bonds) {
      if (!in[bond.a] || !in[bond.b]) continue;
      c.start_radius.emplace_back(rel(bond.a), radius);
      c.end.push_back(rel(bond.b));
      c.colors.insert(c.colors.end(), {colors[bond.a], colors[bond.b]});
    }
  }
}

}  // namespace tessera::app
