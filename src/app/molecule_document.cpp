#include "tessera/app/molecule_document.hpp"

#include <sstream>

#include "tessera/core/status.hpp"
#include "tessera/io/trajectory.hpp"
#include "tessera/mol/align.hpp"
#include "tessera/mol/frame_cache.hpp"
#include "tessera/mol/selection.hpp"

namespace tessera::app {

using nlohmann::json;

namespace {

constexpr std::pair<AtomStyle, const char*> kStyles[] = {
    {AtomStyle::spacefill, "spacefill"}, {AtomStyle::sas, "sas"}, {AtomStyle::stick, "stick"},
    {AtomStyle::ball_and_stick, "ball_and_stick"}, {AtomStyle::lines, "lines"}};

AtomStyle parse_style(const std::string& s) {
  for (auto& [style, name] : kStyles)
    if (s == name) return style;
  throw Error(StatusCode::invalid_input, "session: unknown atom representation \"" + s + "\" (expected spacefill, sas, stick, ball_and_stick or lines)");
}

}  // namespace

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

const char* to_string(AtomStyle s) {
  for (auto& [style, name] : kStyles)
    if (s == style) return name;
  return "spacefill";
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
  if (!align_selection_.empty()) set_alignment(align_selection_);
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

void MoleculeDocument::set_alignment(const std::string& sel) {
  align_selection_ = sel;
  if (!source_) return;
  if (sel.empty()) {
    source_->set_transform({});
  } else {
    auto atoms = mol::Selection(sel).evaluate(*molecule_);
    if (atoms.size() < 3) throw Error(StatusCode::invalid_input, "alignment selection \"" + sel + "\" has fewer than 3 atoms");
    auto first = source_->request(0);
    mol::FrameAligner aligner(first->positions, atoms);
    source_->set_transform([aligner](mol::Frame& f) { aligner(f); });
  }
  current_ = source_->request(frame_);
  dirty_ = true;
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
    auto colors = mol::color_atoms(m, {.scheme = rep.color, .uniform = rep.uniform_color});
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
  for (const auto& r : reps_)
    reps.push_back({{"type", to_string(r.style)},
                    {"selection", r.selection},
                    {"color", mol::to_string(r.color)},
                    {"radius_scale", r.radius_scale},
                    {"probe_radius", r.probe_radius},
                    {"bond_radius", r.bond_radius},
                    {"ball_scale", r.ball_scale},
                    {"visible", r.visible}});
  json s = {{"representations", reps}};
  if (source_) {
    s["trajectory"] = trajectory_path_.string();  // made relative by the workbench
    s["frame"] = frame_;
    s["align"] = align_selection_;
  }
  return s;
}

void MoleculeDocument::apply_settings(const json& s) {
  if (!s.is_object()) return;
  std::vector<AtomRepresentation> reps = reps_;
  if (s.contains("representations")) reps.clear();
  for (const auto& j : s.value("representations", json::array())) {
    AtomRepresentation r;
    r.style = parse_style(j.value("type", "spacefill"));
    r.selection = j.value("selection", "all");
    std::string c = j.value("color", "element");
    auto scheme = mol::parse_color_scheme(c);
    if (!scheme) throw Error(StatusCode::invalid_input, "session: unknown colour scheme \"" + c + "\"");
    r.color = *scheme;
    r.radius_scale = j.value("radius_scale", 1.0f);
    r.probe_radius = j.value("probe_radius", 1.4f);
    r.bond_radius = j.value("bond_radius", r.bond_radius);
    r.ball_scale = j.value("ball_scale", r.ball_scale);
    r.visible = j.value("visible", true);
    if (r.selection != "all") mol::Selection check(r.selection);  // report bad selections at load
    reps.push_back(r);
  }
  reps_ = std::move(reps);
  dirty_ = true;
  if (s.contains("align")) align_selection_ = s["align"].get<std::string>();
  if (s.contains("trajectory")) {
    std::filesystem::path t = s["trajectory"].get<std::string>();
    attach_trajectory(t);
    set_frame(s.value("frame", std::size_t(0)));
  }
}

std::string MoleculeDocument::summary() const {
  const auto& m = *molecule_;
  std::ostringstream o;
  o << m.atom_count() << " atoms, " << m.residue_count() << " residues, " << m.chain_count() << " chains, "
    << m.bonds.size() << " bonds";
  return o.str();
}

}  // namespace tessera::app
