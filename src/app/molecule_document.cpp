#include "tessera/app/molecule_document.hpp"

#include <algorithm>
#include <sstream>

#include "tessera/app/layers/cartoon_layer.hpp"
#include "tessera/app/layers/ses_layer.hpp"
#include "tessera/app/layers/registry.hpp"
#include "tessera/core/status.hpp"
#include "tessera/io/traj/open_trajectory.hpp"
#include "tessera/mol/analysis/rmsf.hpp"
#include "tessera/mol/selection/selection.hpp"

namespace tessera::app {

using nlohmann::json;

MoleculeDocument::MoleculeDocument(std::shared_ptr<mol::Molecule> m) : molecule_(std::move(m)) {
  layers_.add(make_molecule_layer("spacefill", *this));
}

MoleculeDocument::~MoleculeDocument() = default;

std::span<const glm::vec3> MoleculeDocument::positions() const {
  return player_ ? player_->positions() : std::span<const glm::vec3>(molecule_->positions);
}

std::uint64_t MoleculeDocument::revision() const { return combine_revisions(player_ ? player_->revision() : 0, values_revision_); }

const std::vector<std::uint32_t>& MoleculeDocument::require_selection(const std::string& text) const {
  auto it = selections_.find(text);
  if (it == selections_.end()) {
    SelectionEntry e;
    if (!text.empty() && text != "all") e.compiled = std::make_shared<const mol::Selection>(text);  // throws ParseError
    if (selections_.size() > 64) selections_.clear();  // typed-in variants do not pile up
    it = selections_.emplace(text, std::move(e)).first;
  }
  SelectionEntry& e = it->second;
  // Position-independent selections keep their atoms across frames.
  const std::uint64_t rev = e.compiled && e.compiled->depends_on_positions() ? (player_ ? player_->revision() : 0) : 0;
  if (e.positions_revision != rev) {
    ++selection_evaluations_;
    if (!e.compiled) {
      e.atoms.resize(molecule_->atom_count());
      for (std::size_t i = 0; i < e.atoms.size(); ++i) e.atoms[i] = std::uint32_t(i);
    } else {
      e.atoms = e.compiled->evaluate(*molecule_, positions());
    }
    e.positions_revision = rev;
  }
  return e.atoms;
}

Bounds MoleculeDocument::bounds() const {
  return bounds_.require({revision(), layers_.revision()}, [&] {
    Bounds b;
    const auto& m = *molecule_;
    const auto pos = positions();
    std::vector<std::uint8_t> shown(m.atom_count(), 0);
    bool any = false;
    for (const AtomLayer* l : atom_layers()) {
      if (!l->visible()) continue;
      try {
        for (auto i : l->atoms()) shown[i] = 1;
        any = true;
      } catch (const Error&) {
      }
    }
    for (const CartoonLayer* l : layers_.all_of<CartoonLayer>()) {
      if (!l->visible()) continue;
      for (auto i : l->atoms()) shown[i] = 1;
      any = true;
    }
    for (const SesLayer* l : layers_.all_of<SesLayer>()) {
      if (!l->visible()) continue;
      try {
        for (auto i : l->atoms()) shown[i] = 1;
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
  });
}

glm::dvec3 MoleculeDocument::origin() const {
  const Bounds b = bounds();
  return b.empty() ? glm::dvec3(0) : b.center();
}

void MoleculeDocument::attach_trajectory(const std::filesystem::path& path) {
  attach_trajectory(path, io::open_trajectory(path, molecule_->atom_count()));
}

void MoleculeDocument::attach_trajectory(const std::filesystem::path& path, std::unique_ptr<mol::TrajectoryReader> reader) {
  auto player = std::make_unique<TrajectoryPlayer>(molecule_, path, std::move(reader));
  if (player_) {  // a second trajectory keeps the transform the user set
    if (player_->make_whole()) player->set_make_whole(true);
    if (!player_->alignment().empty()) player->set_alignment(player_->alignment());
  }
  player_ = std::move(player);
}

void MoleculeDocument::set_per_atom_values(std::vector<float> values, std::string label) {
  if (!values.empty() && values.size() != molecule_->atom_count())
    throw Error(StatusCode::invalid_input, "per-atom values: " + std::to_string(values.size()) + " for " +
                                               std::to_string(molecule_->atom_count()) + " atoms");
  per_atom_ = std::move(values);
  per_atom_label_ = std::move(label);
  ++values_revision_;
}

std::vector<float> MoleculeDocument::rmsf_values(const std::string& fit_selection, Progress& progress) const {
  if (!player_) throw Error(StatusCode::invalid_input, "RMSF needs a trajectory");
  auto reader = player_->open_reader();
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

// [SECTION] session

json MoleculeDocument::settings() const {
  json layers = json::array();
  for (std::size_t i = 0; i < layers_.size(); ++i) layers.push_back(layers_[i].save());
  json s = {{"representations", layers}};
  if (player_) {
    s["trajectory"] = player_->path().string();  // made relative by the workbench
    s["frame"] = player_->frame();
    s["align"] = player_->alignment();
    s["make_whole"] = player_->make_whole();
    if (rmsf_requested_) s["rmsf"] = {{"fit", rmsf_fit_}};
  }
  return s;
}

void MoleculeDocument::apply_settings(const json& s) {
  if (!s.is_object()) return;
  if (s.contains("representations")) {
    if (!s["representations"].is_array()) throw Error(StatusCode::invalid_input, "session: \"representations\" must be an array");
    std::vector<std::unique_ptr<Layer>> fresh;  // all or nothing: a bad entry leaves the layers as they were
    for (const json& j : s["representations"]) {
      fresh.push_back(make_molecule_layer(j.is_object() ? j.value("type", "spacefill") : "", *this));
      fresh.back()->load(j);
    }
    layers_.clear();
    for (auto& l : fresh) layers_.add(std::move(l));
  }
  if (s.contains("trajectory")) {
    attach_trajectory(s["trajectory"].get<std::string>());
    player_->set_make_whole(s.value("make_whole", false));
    if (s.contains("align")) player_->set_alignment(s["align"].get<std::string>());
    player_->set_frame(s.value("frame", std::size_t(0)));
    if (s.contains("rmsf") && s["rmsf"].is_object()) {
      const std::string fit = s["rmsf"].value("fit", "");
      apply_rmsf(rmsf_values(fit, Progress::none()), fit);
    }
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
