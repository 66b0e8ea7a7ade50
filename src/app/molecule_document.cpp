#include "tessera/app/molecule_document.hpp"

#include <algorithm>
#include <sstream>

#include "tessera/core/status.hpp"
#include "tessera/io/params_json.hpp"
#include "tessera/io/traj/open_trajectory.hpp"
#include "tessera/mol/analysis/align.hpp"
#include "tessera/mol/traj/frame_cache.hpp"
#include "tessera/mol/analysis/rmsf.hpp"
#include "tessera/mol/selection/selection.hpp"

namespace tessera::app {

using nlohmann::json;

MoleculeDocument::MoleculeDocument(std::shared_ptr<mol::Molecule> m) : molecule_(std::move(m)) {}

Bounds MoleculeDocument::bounds() const {
  // What is shown: the atoms of the visible representations (fit ignores hidden water).
  Bounds b;
  const auto& m = *molecule_;
  const auto pos = positions();
  std::vector<std::uint8_t> shown(m.atom_count(), 0);
  bool any = false;
  for (const auto& r : reps_) {
    if (!r.visible) continue;
    try {
      for (auto i : selected_atoms(r)) shown[i] = 1;
      any = true;
    } catch (const Error&) {
    }
  }
  for (std::size_t i = 0; i < m.atom_count(); ++i) {
    if (any && !shown[i]) continue;
    glm::dvec3 p(pos[i]);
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
  return mol::Selection(rep.selection).evaluate(*molecule_, positions());
}

std::span<const glm::vec3> MoleculeDocument::positions() const {
  return current_ ? std::span<const glm::vec3>(current_->positions) : std::span<const glm::vec3>(molecule_->positions);
}

std::size_t MoleculeDocument::frame_count() const { return source_ ? source_->frame_count() : 1; }

void MoleculeDocument::attach_trajectory(const std::filesystem::path& path) {
  auto reader = io::open_trajectory(path, molecule_->atom_count());
  if (reader->atom_count() != molecule_->atom_count())
    throw Error(StatusCode::invalid_input, path.string() + ": trajectory has " + std::to_string(reader->atom_count()) +
                                               " atoms, the structure " + std::to_string(molecule_->atom_count()));
  source_ = std::make_shared<mol::FrameSource>(std::move(reader));
  trajectory_path_ = std::filesystem::absolute(path);
  frame_ = 0;
  current_ = source_->request(0);
  if (!align_selection_.empty() || make_whole_) update_transform();
  dirty_ = true;
}

void MoleculeDocument::set_frame(std::size_t i, int direction) {
  if (!source_) return;
  i = std::min(i, source_->frame_count() - 1);
  if (current_ && i == frame_) return;
  current_ = source_->request(i, direction);
  frame_ = i;
  dirty_ = true;
}

void MoleculeDocument::set_frame_interpolated(std::size_t i, float t) {
  if (!source_) return;
  const std::size_t last = source_->frame_count() - 1;
  i = std::min(i, last);
  if (t <= 0.0f || i == last) { set_frame(i, +1); return; }
  auto a = source_->request(i, +1), b = source_->request(i + 1, +1);
  auto f = std::make_shared<mol::Frame>();
  mol::interpolate(*a, *b, t, *f);
  current_ = f;
  frame_ = i;
  dirty_ = true;
}

void MoleculeDocument::set_alignment(const std::string& sel) {
  align_selection_ = sel;
  update_transform();
}

void MoleculeDocument::set_make_whole(bool on) {
  make_whole_ = on;
  update_transform();
}

void MoleculeDocument::update_transform() {
  if (!source_) return;
  std::vector<std::uint32_t> groups;
  if (make_whole_) groups = mol::residue_groups(*molecule_);
  std::optional<mol::FrameAligner> aligner;
  if (!align_selection_.empty()) {
    auto atoms = mol::Selection(align_selection_).evaluate(*molecule_);
    if (atoms.size() < 3) throw Error(StatusCode::invalid_input, "alignment selection \"" + align_selection_ + "\" has fewer than 3 atoms");
    source_->set_transform({});
    auto first = std::make_shared<mol::Frame>(*source_->request(0));
    if (make_whole_) mol::make_whole(*first, groups);
    aligner.emplace(first->positions, atoms);
  }
  if (!make_whole_ && !aligner) {
    source_->set_transform({});
  } else {
    source_->set_transform([groups, aligner, whole = make_whole_](mol::Frame& f) {
      if (whole) mol::make_whole(f, groups);
      if (aligner) (*aligner)(f);
    });
  }
  current_ = source_->request(frame_);
  dirty_ = true;
}

void MoleculeDocument::set_per_atom_values(std::vector<float> values, std::string label) {
  if (!values.empty() && values.size() != molecule_->atom_count())
    throw Error(StatusCode::invalid_input, "per-atom values: " + std::to_string(values.size()) + " for " +
                                               std::to_string(molecule_->atom_count()) + " atoms");
  per_atom_ = std::move(values);
  per_atom_label_ = std::move(label);
  dirty_ = true;
}

std::vector<float> MoleculeDocument::rmsf_values(const std::string& fit_selection, Progress& progress) const {
  if (!source_) throw Error(StatusCode::invalid_input, "RMSF needs a trajectory");
  auto reader = io::open_trajectory(trajectory_path_, molecule_->atom_count());
  mol::RmsfParams p;
  if (!fit_selection.empty()) p.fit_selection = mol::Selection(fit_selection).evaluate(*molecule_);
  auto r = mol::rmsf(*reader, p, progress);
  if (r.status.code == StatusCode::cancelled) throw Cancelled();
  std::vector<float> v(molecule_->atom_count(), 0.0f);
  for (std::size_t k = 0; k < r.atoms.size(); ++k) v[r.atoms[k]] = float(r.rmsf_angstrom[k]);
  return v;
}

void MoleculeDocument::apply_rmsf(std::vector<float> values, const std::string& fit_selection) {
  set_per_atom_values(std::move(values), "RMSF [A]");
  rmsf_fit_ = fit_selection;
  rmsf_requested_ = true;
}

void MoleculeDocument::compute_rmsf(const std::string& fit_selection, Progress& progress) {
  apply_rmsf(rmsf_values(fit_selection, progress), fit_selection);
}

void MoleculeDocument::release_gpu() {
  gpu_.clear();
  dirty_ = true;
}

void MoleculeDocument::rebuild() {
  const auto& m = *molecule_;
  Bounds b = bounds();
  glm::dvec3 origin = b.empty() ? glm::dvec3(0) : b.center();
  const auto pos = positions();
  auto rel = [&](std::uint32_t i) { return glm::vec3(glm::dvec3(pos[i]) - origin); };
  gpu_.clear();
  for (const auto& rep : reps_) {
    RepGpu g;
    auto atoms = selected_atoms(rep);
    // Scalar schemes span the range of the atoms this representation shows (RMSF of the protein
    // is not drowned by the waters' large values).
    float lo = 0, hi = 0;
    const std::vector<float>* scalar = rep.color == mol::ColorScheme::per_atom ? &per_atom_
                                     : rep.color == mol::ColorScheme::b_factor ? &m.b_factor : nullptr;
    if (scalar && scalar->size() == m.atom_count() && !atoms.empty()) {
      lo = hi = (*scalar)[atoms[0]];
      for (auto i : atoms) { lo = std::min(lo, (*scalar)[i]); hi = std::max(hi, (*scalar)[i]); }
      if (hi <= lo) hi = lo + 1.0f;
    }
    auto colors = mol::color_atoms(m, {.scheme = rep.color, .uniform = rep.uniform_color, .per_atom = per_atom_,
                                       .range_min = lo, .range_max = hi});
    std::vector<std::uint8_t> in(m.atom_count(), 0);
    for (auto i : atoms) in[i] = 1;
    if (rep.style != AtomStyle::lines) {
      std::vector<glm::vec4> cr(atoms.size());
      std::vector<Rgba> col(atoms.size());
      for (std::size_t k = 0; k < atoms.size(); ++k) {
        auto i = atoms[k];
        float r = m.radius[i] * rep.radius_scale;
        if (rep.style == AtomStyle::sas) r = m.radius[i] + rep.probe_radius;
        if (rep.style == AtomStyle::stick) r = rep.bond_radius;
        if (rep.style == AtomStyle::ball_and_stick) r = m.radius[i] * rep.ball_scale * rep.radius_scale;
        cr[k] = glm::vec4(rel(i), r);
        col[k] = colors[i];
      }
      g.spheres = std::make_unique<render::GpuSpheres>();
      g.spheres->upload({.origin = origin, .center_radius = cr, .colors = col});
    }
    if (rep.style == AtomStyle::stick || rep.style == AtomStyle::ball_and_stick || rep.style == AtomStyle::lines) {
      std::vector<glm::vec4> start;
      std::vector<glm::vec3> end, line_pos;
      std::vector<Rgba> col, line_col;
      for (const auto& bond : m.bonds) {
        if (!in[bond.a] || !in[bond.b]) continue;
        if (rep.style == AtomStyle::lines) {
          glm::vec3 pa = rel(bond.a), pb = rel(bond.b), mid = 0.5f * (pa + pb);
          line_pos.insert(line_pos.end(), {pa, mid, mid, pb});
          line_col.insert(line_col.end(), {colors[bond.a], colors[bond.b]});
        } else {
          start.emplace_back(rel(bond.a), rep.style == AtomStyle::stick ? rep.bond_radius : rep.bond_radius * 0.75f);
          end.push_back(rel(bond.b));
          col.insert(col.end(), {colors[bond.a], colors[bond.b]});
        }
      }
      if (rep.style == AtomStyle::lines) {
        std::vector<float> w(line_col.size(), 1.5f);
        g.lines = std::make_unique<render::GpuLines>();
        g.lines->upload({.origin = origin, .positions = line_pos, .colors = line_col, .widths_px = w});
      } else {
        g.bonds = std::make_unique<render::GpuCylinders>();
        g.bonds->upload({.origin = origin, .start_radius = start, .end = end, .colors = col});
      }
    }
    gpu_.push_back(std::move(g));
  }
  dirty_ = false;
}

void MoleculeDocument::draw(const render::Renderer& r, const render::FrameView& f) {
  if (!visible) return;
  if (dirty_) rebuild();
  for (std::size_t i = 0; i < reps_.size(); ++i) {
    if (!reps_[i].visible) continue;
    if (gpu_[i].spheres) r.draw(f, *gpu_[i].spheres, {});
    if (gpu_[i].bonds) r.draw(f, *gpu_[i].bonds, {});
    if (gpu_[i].lines) r.draw(f, *gpu_[i].lines);
  }
}

json MoleculeDocument::settings() const {
  json reps = json::array();
  for (const auto& r : reps_) reps.push_back(io::write_fields(atom_representation_fields, r));
  json s = {{"representations", reps}};
  if (source_) {
    s["trajectory"] = trajectory_path_.string();  // made relative by the workbench
    s["frame"] = frame_;
    s["align"] = align_selection_;
    s["make_whole"] = make_whole_;
    if (rmsf_requested_) s["rmsf"] = {{"fit", rmsf_fit_}};
  }
  return s;
}

void MoleculeDocument::apply_settings(const json& s) {
  if (!s.is_object()) return;
  std::vector<AtomRepresentation> reps = reps_;
  if (s.contains("representations")) reps.clear();
  for (const auto& j : s.value("representations", json::array())) {
    AtomRepresentation r;
    io::read_fields(atom_representation_fields, j, r, "session: representation");
    if (r.selection != "all") mol::Selection check(r.selection);  // report bad selections at load
    reps.push_back(r);
  }
  reps_ = std::move(reps);
  dirty_ = true;
  if (s.contains("align")) align_selection_ = s["align"].get<std::string>();
  make_whole_ = s.value("make_whole", make_whole_);
  if (s.contains("trajectory")) {
    std::filesystem::path t = s["trajectory"].get<std::string>();
    attach_trajectory(t);
    set_frame(s.value("frame", std::size_t(0)));
    if (s.contains("rmsf") && s["rmsf"].is_object()) compute_rmsf(s["rmsf"].value("fit", ""), Progress::none());
  }
}

std::string MoleculeDocument::summary() const {
  const auto& m = *molecule_;
  std::ostringstream o;
  auto n = [&](std::size_t k, const char* word) { o << k << ' ' << word << (k == 1 ? "" : "s"); };
  n(m.atom_count(), "atom"), o << ", ", n(m.residue_count(), "residue"), o << ", ", n(m.chain_count(), "chain"), o << ", ";
  n(m.bonds.size(), "bond");
  return o.str();
}

}  // namespace tessera::app
