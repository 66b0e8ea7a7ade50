#include "tessera/app/molecule_document.hpp"

#include <sstream>

#include "tessera/core/status.hpp"
#include "tessera/mol/selection.hpp"

namespace tessera::app {

using nlohmann::json;

namespace {

const char* to_string(AtomStyle s) { return s == AtomStyle::sas ? "sas" : "spacefill"; }

AtomStyle parse_style(const std::string& s) {
  if (s == "spacefill") return AtomStyle::spacefill;
  if (s == "sas") return AtomStyle::sas;
  throw Error(StatusCode::invalid_input, "session: unknown atom representation \"" + s + "\" (expected spacefill or sas)");
}

}  // namespace

MoleculeDocument::MoleculeDocument(std::shared_ptr<mol::Molecule> m) : molecule_(std::move(m)) {}

Bounds MoleculeDocument::bounds() const {
  Bounds b;
  const auto& m = *molecule_;
  for (std::size_t i = 0; i < m.atom_count(); ++i) {
    glm::dvec3 p(m.positions[i]);
    double r = m.radius[i];
    b.add(p - r);
    b.add(p + r);
  }
  return b;
}

std::vector<std::uint32_t> MoleculeDocument::selected_atoms(const AtomRepresentation& rep) const {
  if (rep.selection.empty() || rep.selection == "all") {
    std::vector<std::uint32_t> all(molecule_->atom_count());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = std::uint32_t(i);
    return all;
  }
  return mol::Selection(rep.selection).evaluate(*molecule_);
}

void MoleculeDocument::release_gpu() {
  spheres_.clear();
  dirty_ = true;
}

void MoleculeDocument::rebuild() {
  const auto& m = *molecule_;
  Bounds b = bounds();
  glm::dvec3 origin = b.empty() ? glm::dvec3(0) : b.center();
  spheres_.clear();
  for (const auto& rep : reps_) {
    auto atoms = selected_atoms(rep);
    auto colors_all = mol::color_atoms(m, {.scheme = rep.color, .uniform = rep.uniform_color});
    std::vector<glm::vec4> cr(atoms.size());
    std::vector<Rgba> col(atoms.size());
    const float extra = rep.style == AtomStyle::sas ? rep.probe_radius : 0.0f;
    for (std::size_t k = 0; k < atoms.size(); ++k) {
      auto i = atoms[k];
      cr[k] = glm::vec4(glm::vec3(glm::dvec3(m.positions[i]) - origin), m.radius[i] * rep.radius_scale + extra);
      col[k] = colors_all[i];
    }
    auto gpu = std::make_unique<render::GpuSpheres>();
    gpu->upload({.origin = origin, .center_radius = cr, .colors = col});
    spheres_.push_back(std::move(gpu));
  }
  dirty_ = false;
}

void MoleculeDocument::draw(const render::Renderer& r, const render::FrameView& f) {
  if (!visible) return;
  if (dirty_) rebuild();
  for (std::size_t i = 0; i < reps_.size(); ++i)
    if (reps_[i].visible) r.draw(f, *spheres_[i], {});
}

json MoleculeDocument::settings() const {
  json reps = json::array();
  for (const auto& r : reps_)
    reps.push_back({{"type", to_string(r.style)},
                    {"selection", r.selection},
                    {"color", mol::to_string(r.color)},
                    {"radius_scale", r.radius_scale},
                    {"probe_radius", r.probe_radius},
                    {"visible", r.visible}});
  return {{"representations", reps}};
}

void MoleculeDocument::apply_settings(const json& s) {
  if (!s.is_object() || !s.contains("representations")) return;
  std::vector<AtomRepresentation> reps;
  for (const auto& j : s["representations"]) {
    AtomRepresentation r;
    r.style = parse_style(j.value("type", "spacefill"));
    r.selection = j.value("selection", "all");
    std::string c = j.value("color", "element");
    auto scheme = mol::parse_color_scheme(c);
    if (!scheme) throw Error(StatusCode::invalid_input, "session: unknown colour scheme \"" + c + "\"");
    r.color = *scheme;
    r.radius_scale = j.value("radius_scale", 1.0f);
    r.probe_radius = j.value("probe_radius", 1.4f);
    r.visible = j.value("visible", true);
    if (r.selection != "all") mol::Selection check(r.selection);  // report bad selections at load
    reps.push_back(r);
  }
  reps_ = std::move(reps);
  dirty_ = true;
}

std::string MoleculeDocument::summary() const {
  const auto& m = *molecule_;
  std::ostringstream o;
  o << m.atom_count() << " atoms, " << m.residue_count() << " residues, " << m.chain_count() << " chains, "
    << m.bonds.size() << " bonds";
  return o.str();
}

}  // namespace tessera::app
