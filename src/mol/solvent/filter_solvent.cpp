#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <limits>
#include <string>

#include "filter_distance.hpp"
#include "tessera/mol/solvent/periodic_cell.hpp"
#include "tessera/mol/selection/selection.hpp"
#include "tessera/mol/solvent/filters.hpp"

namespace tessera::mol {

const char* to_string(FilterCriterion c) {
  switch (c) {
    case FilterCriterion::none: return "none";
    case FilterCriterion::radius: return "radius";
    case FilterCriterion::charge: return "charge";
    case FilterCriterion::distance: return "distance";
    case FilterCriterion::speed: return "speed";
  }
  return "?";
}

std::vector<std::uint8_t> SolventFilterResult::atom_mask(const Molecule& mol) const {
  std::vector<std::uint8_t> mask(mol.atom_count(), 0);
  for (std::size_t m = 0; m < molecules.size() && m < passed.size(); ++m) {
    if (!passed[m]) continue;
    const Residue& r = mol.residues[molecules[m]];
    std::fill_n(mask.begin() + r.first_atom, r.atom_count, std::uint8_t(1));
  }
  return mask;
}

std::vector<std::uint32_t> solvent_molecules(const Molecule& mol, bool include_ions) {
  std::vector<std::uint32_t> out;
  for (std::uint32_t r = 0; r < mol.residues.size(); ++r) {
    const Residue& res = mol.residues[r];
    if (res.atom_count == 0) continue;
    bool solvent = true;
    for (std::uint32_t a = res.first_atom; a < res.first_atom + res.atom_count && solvent; ++a) {
      const AtomClass c = mol.classification[a];
      solvent = c == AtomClass::water || (include_ions && c == AtomClass::ion);
    }
    if (solvent) out.push_back(r);
  }
  return out;
}

namespace {

Status bad(std::string message) { return Status::error(StatusCode::invalid_input, "solvent filter: " + std::move(message)); }

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string interval_text(const FilterInterval& i) {
  char buf[72];
  std::snprintf(buf, sizeof buf, "[%g, %g]", i.lo, i.hi);  // not "[" + ...: GCC 12 warns falsely (-Wrestrict)
  return buf;
}

Status check_interval(const char* what, const char* unit, const std::optional<FilterInterval>& i) {
  if (!i) return Status::success();
  if (std::isnan(i->lo) || std::isnan(i->hi)) return bad(std::string(what) + " interval has a NaN bound");
  if (i->lo > i->hi)
    return bad(std::string(what) + " interval " + interval_text(*i) + " " + unit + " is empty (lo > hi)");
  return Status::success();
}

bool active(const SolventFilterParams& p, FilterCriterion c) {
  switch (c) {
    case FilterCriterion::radius: return p.radius.has_value();
    case FilterCriterion::charge: return p.charge.has_value();
    case FilterCriterion::distance: return p.distance.has_value();
    case FilterCriterion::speed: return p.speed.has_value();
    case FilterCriterion::none: return false;
  }
  return false;
}

constexpr FilterCriterion kCriteria[] = {FilterCriterion::radius, FilterCriterion::charge, FilterCriterion::distance,
                                         FilterCriterion::speed};

}  // namespace

Status validate(const SolventFilterParams& p, const Molecule& mol) {
  if (Status s = check_interval("radius", "Å", p.radius); !s.ok()) return s;
  if (Status s = check_interval("charge", "e", p.charge); !s.ok()) return s;
  if (Status s = check_interval("speed", "Å/ps", p.speed); !s.ok()) return s;
  if (p.distance && !(std::isfinite(*p.distance) && *p.distance >= 0.0))
    return bad("distance " + num(*p.distance) + " Å must be finite and >= 0");
  if (p.colour_by != FilterCriterion::none && !active(p, p.colour_by))
    return bad(std::string("colour_by ") + to_string(p.colour_by) + " is not an active criterion");
  if (solvent_molecules(mol, p.include_ions).empty())
    return bad(std::string("the structure has no solvent molecules (residues classified water") +
               (p.include_ions ? " or ion)" : ")"));
  if (p.charge && !mol.has_file_charges)
    return bad("the charge filter needs partial charges from the file (PQR, PSF); this structure has none");
  if (p.distance) {
    std::size_t n = 0;
    detail::protein_max_radius(mol, &n);
    if (n == 0) return bad("the distance filter needs protein atoms; the structure has none");
  }
  return Status::success();
}

namespace {

SolventFilterResult evaluate(const Molecule& mol, std::span<const glm::vec3> pos, const Box* box, const Frame* previous,
                             const SolventFilterParams& p, const Selection* selection) {
  const auto t0 = std::chrono::steady_clock::now();
  SolventFilterResult r;
  if (pos.size() != mol.atom_count()) {
    r.status = bad(std::to_string(pos.size()) + " positions for " + std::to_string(mol.atom_count()) + " atoms");
    return r;
  }
  if (previous && previous->positions.size() != mol.atom_count()) {
    r.status = bad("previous frame has " + std::to_string(previous->positions.size()) + " positions for " +
                   std::to_string(mol.atom_count()) + " atoms");
    return r;
  }
  r.status = validate(p, mol);
  if (!r.status.ok()) return r;
  const bool periodic = box && box->present;
  const PeriodicCell cell = periodic ? PeriodicCell(*box) : PeriodicCell();
  if (p.distance && periodic) {
    const double reach = *p.distance + detail::protein_max_radius(mol);
    if (!(reach < 0.5 * cell.min_width())) {
      r.status = bad("distance " + num(*p.distance) + " Å plus the largest protein radius (" + num(reach) +
                     " Å) is not below half the cell's smallest width (" + num(0.5 * cell.min_width()) + " Å)");
      return r;
    }
  }
  auto mic = [&](glm::dvec3 d) { return periodic ? cell.minimum_image(d) : d; };

  r.molecules = solvent_molecules(mol, p.include_ions);
  const std::size_t n = r.molecules.size();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  if (p.radius) {
    r.radius.assign(n, nan);
    for (std::size_t m = 0; m < n; ++m) {
      const Residue& res = mol.residues[r.molecules[m]];
      const glm::dvec3 first(pos[res.first_atom]);
      glm::dvec3 sum(0.0);
      for (std::uint32_t a = res.first_atom; a < res.first_atom + res.atom_count; ++a) sum += mic(glm::dvec3(pos[a]) - first);
      const glm::dvec3 centre = sum / double(res.atom_count);  // relative to the first atom
      double radius = 0.0;
      for (std::uint32_t a = res.first_atom; a < res.first_atom + res.atom_count; ++a)
        radius = std::max(radius, glm::length(mic(glm::dvec3(pos[a]) - first) - centre) + mol.radius[a]);
      r.radius[m] = float(radius);
    }
  }
  if (p.charge) {
    r.charge.assign(n, 0.0f);
    for (std::size_t m = 0; m < n; ++m) {
      const Residue& res = mol.residues[r.molecules[m]];
      double q = 0.0;
      for (std::uint32_t a = res.first_atom; a < res.first_atom + res.atom_count; ++a) q += mol.charge[a];
      r.charge[m] = float(q);
    }
  }
  if (p.distance) r.distance = detail::surface_distance(mol, pos, box, r.molecules, *p.distance, p.max_threads);
  if (p.speed) {
    r.speed.assign(n, nan);
    if (previous && p.time_step_ps > 0.0)
      for (std::size_t m = 0; m < n; ++m) {
        const std::uint32_t a = mol.residues[r.molecules[m]].first_atom;
        const glm::dvec3 d = mic(glm::dvec3(pos[a]) - glm::dvec3(previous->positions[a]));
        r.speed[m] = float(glm::length(d) / p.time_step_ps);
      }
  }

  // Combine the active criteria, then the selection.
  std::vector<std::uint8_t> selected;
  if (selection) {
    const std::vector<std::uint8_t> mask = selection->mask(mol, pos, periodic ? box : nullptr);
    std::vector<std::uint8_t> is_solvent(mol.atom_count(), 0);
    for (std::uint32_t res : r.molecules) {
      const Residue& rr = mol.residues[res];
      std::fill_n(is_solvent.begin() + rr.first_atom, rr.atom_count, std::uint8_t(1));
    }
    std::size_t any = 0, solvent = 0;
    for (std::size_t i = 0; i < mask.size(); ++i) any += mask[i], solvent += mask[i] && is_solvent[i];
    if (any > 0 && solvent == 0) {
      r.status = bad("selection \"" + selection->text() + "\" selects " + std::to_string(any) +
                     " atoms, none of them in a solvent molecule");
      return r;
    }
    selected.assign(n, 0);
    for (std::size_t m = 0; m < n; ++m) {
      const Residue& rr = mol.residues[r.molecules[m]];
      for (std::uint32_t a = rr.first_atom; a < rr.first_atom + rr.atom_count; ++a)
        if (mask[a]) { selected[m] = 1; break; }
    }
  }
  r.passed.assign(n, 0);
  const bool all = p.combine == FilterCombine::all_of;
  for (std::size_t m = 0; m < n; ++m) {
    bool any_active = false, pass = all;
    auto take = [&](bool ok) {
      any_active = true;
      pass = all ? (pass && ok) : (pass || ok);
    };
    if (p.radius) take(p.radius->contains(r.radius[m]));
    if (p.charge) take(p.charge->contains(r.charge[m]));
    if (p.distance) take(r.distance[m] <= *p.distance);
    if (p.speed) take(p.speed->contains(r.speed[m]));
    if (!any_active) pass = true;
    if (selection) pass = pass && selected[m];
    r.passed[m] = pass;
    r.passed_count += pass;
  }

  r.value_criterion = p.colour_by;
  if (r.value_criterion == FilterCriterion::none)
    for (FilterCriterion c : kCriteria)
      if (active(p, c)) { r.value_criterion = c; break; }
  switch (r.value_criterion) {
    case FilterCriterion::radius: r.value = r.radius; break;
    case FilterCriterion::charge: r.value = r.charge; break;
    case FilterCriterion::distance: r.value = r.distance; break;
    case FilterCriterion::speed: r.value = r.speed; break;
    case FilterCriterion::none: break;
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace

SolventFilterResult filter_solvent(const Molecule& mol, std::span<const glm::vec3> positions, const Box* box,
                                   const Frame* previous, const SolventFilterParams& params) {
  std::optional<Selection> sel;
  if (!params.selection.empty()) {
    try {
      sel.emplace(params.selection);
    } catch (const Error& e) {
      SolventFilterResult r;
      r.status = bad(std::string("selection: ") + e.what());
      return r;
    }
  }
  return evaluate(mol, positions, box, previous, params, sel ? &*sel : nullptr);
}

SolventFilterResult filter_solvent(const Molecule& mol, const Frame& current, const Frame* previous,
                                   const SolventFilterParams& params) {
  SolventFilterParams p = params;
  if (p.time_step_ps <= 0.0 && previous) p.time_step_ps = current.time_ps - previous->time_ps;
  return filter_solvent(mol, current.positions, &current.box, previous, p);
}

SolventFilter::SolventFilter(const Molecule& mol, SolventFilterParams params) : mol_(&mol), params_(std::move(params)) {
  if (Status s = validate(params_, mol); !s.ok()) throw Error(s.code, s.message);
  if (!params_.selection.empty()) selection_ = std::make_unique<Selection>(params_.selection);
}

SolventFilter::~SolventFilter() = default;
SolventFilter::SolventFilter(SolventFilter&&) noexcept = default;
SolventFilter& SolventFilter::operator=(SolventFilter&&) noexcept = default;

const SolventFilterResult& SolventFilter::update(const Frame& frame) {
  const bool consecutive = has_previous_ && frame.index == previous_.index + 1;
  SolventFilterParams p = params_;
  if (consecutive && p.time_step_ps <= 0.0) p.time_step_ps = frame.time_ps - previous_.time_ps;
  result_ = evaluate(*mol_, frame.positions, &frame.box, consecutive ? &previous_ : nullptr, p, selection_.get());
  if (p.speed) {
    previous_ = frame;
    has_previous_ = true;
  }
  return result_;
}

}  // namespace tessera::mol
