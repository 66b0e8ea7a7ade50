#include "tessera/app/layers/solvent_filter_layer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "tessera/app/molecule_document.hpp"
#include "tessera/core/palette.hpp"
#include "tessera/core/spatial_grid.hpp"
#include "tessera/mol/solvent/periodic_cell.hpp"
#include "tessera/io/params_json.hpp"
#include "tessera/mol/selection/selection.hpp"
#include "tessera/mol/structure/color_scheme.hpp"

namespace tessera::app {

using nlohmann::json;

namespace {

// Whole cell vectors that bring each passing molecule next to the protein: a water within 3 Å of
// the surface under the minimum image may sit in the file at the far side of the box (beside the
// protein's periodic image, which is not drawn). First atom tested against the protein atoms
// within `reach`, in the 27 images; none found: the molecule stays where it is.
std::vector<glm::vec3> protein_side_shifts(const mol::Molecule& m, std::span<const glm::vec3> pos, const mol::Box& box,
                                           const mol::SolventFilterResult& r, float reach) {
  std::vector<glm::vec3> shift(r.molecules.size(), glm::vec3(0.0f));
  const mol::PeriodicCell cell(box);
  if (!cell.present()) return shift;
  std::vector<glm::vec3> protein;
  for (std::uint32_t a = 0; a < m.atom_count(); ++a)
    if (m.classification[a] == mol::AtomClass::protein) protein.push_back(pos[a]);
  if (protein.empty()) return shift;
  const SpatialGrid grid(protein, std::max(reach, 1.0f));
  const glm::dmat3& v = cell.vectors();
  for (std::size_t k = 0; k < r.molecules.size(); ++k) {
    if (!r.passed[k]) continue;
    const glm::vec3 p = pos[m.residues[r.molecules[k]].first_atom];
    if (grid.any_within(p, reach)) continue;
    for (int i = -1; i <= 1 && shift[k] == glm::vec3(0.0f); ++i)
      for (int j = -1; j <= 1 && shift[k] == glm::vec3(0.0f); ++j)
        for (int l = -1; l <= 1; ++l) {
          const glm::vec3 t(double(i) * v[0] + double(j) * v[1] + double(l) * v[2]);
          if ((i || j || l) && grid.any_within(p + t, reach)) {
            shift[k] = t;
            break;
          }
        }
  }
  return shift;
}

}  // namespace

SolventFilterLayer::SolventFilterLayer(MoleculeDocument& doc) : Layer("solvent_filter"), doc_(doc) {}
SolventFilterLayer::~SolventFilterLayer() = default;

std::string SolventFilterLayer::label() const {
  std::string s = "solvent filter";
  if (stats_.status.ok() && stats_.solvent_molecules > 0) {
    s += ": ";
    s += std::to_string(stats_.passed);
    s += " of ";
    s += std::to_string(stats_.solvent_molecules);
  }
  return s;
}

json SolventFilterLayer::settings() const {
  SolventFilterRepresentation r = rep_;
  r.visible = visible();
  return io::write_fields(solvent_filter_representation_fields, r);
}

void SolventFilterLayer::apply_settings(const json& j) {
  if (!j.is_object()) throw Error(StatusCode::invalid_input, "session: every representation must be an object");
  SolventFilterRepresentation r = rep_;
  r.visible = visible();
  io::read_fields(solvent_filter_representation_fields, j, r, "session: solvent_filter");
  if (!r.selection.empty()) mol::Selection check(r.selection);  // a bad selection fails the load with its column
  rep_ = std::move(r);
  set_visible(rep_.visible);
  touch();
}

std::uint64_t SolventFilterLayer::source_revision() const { return doc_.revision(); }

void SolventFilterLayer::evaluate() {
  const mol::Molecule& m = doc_.molecule();
  const auto t0 = std::chrono::steady_clock::now();
  stats_.status = Status::success();
  if (!filter_ || filter_settings_ != settings_revision()) {
    filter_.reset();
    filter_settings_ = settings_revision();
    stats_.status = capture_status([&] { filter_ = std::make_unique<mol::SolventFilter>(m, to_filter_params(rep_)); });
    if (!stats_.status.ok()) {
      result_ = {};
      return;
    }
  }
  if (doc_.has_trajectory()) {
    result_ = filter_->update(doc_.player()->current());
    box_ = doc_.player()->current().box;
    stats_.frame = doc_.player()->frame();
  } else {
    mol::Frame f;  // the structure itself; its cell (if the file has one) makes distances periodic
    f.positions.assign(doc_.positions().begin(), doc_.positions().end());
    if (m.has_cell) {
      f.box.present = true;
      f.box.lengths = {m.cell_lengths.x, m.cell_lengths.y, m.cell_lengths.z};
      f.box.angles_deg = {m.cell_angles_deg.x, m.cell_angles_deg.y, m.cell_angles_deg.z};
    }
    result_ = filter_->update(f);
    box_ = f.box;
    stats_.frame = 0;
  }
  stats_.status = result_.status;
  stats_.solvent_molecules = result_.molecules.size();
  stats_.passed = result_.passed_count;
  stats_.value_criterion = result_.value_criterion;
  stats_.value_lo = stats_.value_hi = 0.0;
  bool any = false;
  for (std::size_t k = 0; k < result_.value.size(); ++k) {
    const double v = result_.value[k];
    if (!result_.passed[k] || !std::isfinite(v)) continue;
    stats_.value_lo = any ? std::min(stats_.value_lo, v) : v;
    stats_.value_hi = any ? std::max(stats_.value_hi, v) : v;
    any = true;
  }
  ++stats_.evaluations;
  stats_.evaluate_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void SolventFilterLayer::build(LayerBatches& out) {
  evaluate();
  if (!stats_.status.ok() || result_.passed_count == 0) return;
  const mol::Molecule& m = doc_.molecule();
  const glm::dvec3 origin = doc_.origin();
  const auto pos = doc_.positions();
  const std::vector<Rgba> element = rep_.coloring == FilterColoring::element
                                        ? mol::color_atoms(m, {.scheme = mol::ColorScheme::element})
                                        : std::vector<Rgba>{};
  double lo = rep_.gradient_lo, hi = rep_.gradient_hi;
  if (lo == 0.0 && hi == 0.0) lo = stats_.value_lo, hi = stats_.value_hi;
  auto molecule_color = [&](std::size_t k) {
    const double v = result_.value.empty() ? 0.0 : double(result_.value[k]);
    switch (rep_.coloring) {
      case FilterColoring::two_colour: return v < rep_.split ? rep_.low_color : rep_.high_color;
      case FilterColoring::gradient:
        // An unknown value (beyond the distance reach, no speed yet) sits at the far end.
        return ramp_color(Ramp::blue_white_red, !std::isfinite(v) ? 1.0 : hi > lo ? (v - lo) / (hi - lo) : 0.5);
      default: return rep_.low_color;
    }
  };
  // The reach: the filter distance plus the largest protein radius and a water's size; without a
  // distance criterion, a hydration-shell reach.
  const float reach = (rep_.use_distance ? rep_.distance : 6.0f) + 2.0f + 2.0f;
  const std::vector<glm::vec3> shift = rep_.beside_protein && box_.present
                                           ? protein_side_shifts(m, pos, box_, result_, reach)
                                           : std::vector<glm::vec3>(result_.molecules.size(), glm::vec3(0.0f));
  SphereData& s = out.spheres.emplace_back();
  s.origin = origin;
  for (std::size_t k = 0; k < result_.molecules.size(); ++k) {
    if (!result_.passed[k]) continue;
    const mol::Residue& r = m.residues[result_.molecules[k]];
    const Rgba c = molecule_color(k);
    for (std::uint32_t a = r.first_atom; a < r.first_atom + r.atom_count; ++a) {
      s.center_radius.emplace_back(glm::vec3(glm::dvec3(pos[a] + shift[k]) - origin), m.radius[a] * rep_.radius_scale);
      s.colors.push_back(element.empty() ? c : element[a]);
    }
  }
}

}  // namespace tessera::app
