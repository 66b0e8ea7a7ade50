// The solvent filter layer: its settings survive a session and a bad value names its key; the
// spheres drawn are exactly the atoms of the molecules that pass, each within the filter distance
// of a protein atom's vdW surface by brute force; on a trajectory the filter follows the player
// frame by frame; colours follow the value; bad criteria show an error instead of throwing.
#include <gtest/gtest.h>

#include <fstream>

#include "tessera/app/layers/registry.hpp"
#include "tessera/app/layers/solvent_filter_layer.hpp"
#include "tessera/app/molecule_document.hpp"
#include "tessera/app/workbench.hpp"
#include "tessera/core/palette.hpp"
#include "tessera/core/spatial_grid.hpp"
#include "tessera/core/status.hpp"
#include "test_paths.hpp"

using namespace tessera;
using namespace tessera::app;
using nlohmann::json;

namespace {

SolventFilterLayer& add_filter(MoleculeDocument& d) {
  return dynamic_cast<SolventFilterLayer&>(d.layers().add(make_molecule_layer("solvent_filter", d)));
}

MoleculeDocument& open_tem1(Workbench& wb, bool trajectory) {
  auto& d = dynamic_cast<MoleculeDocument&>(wb.open(test::shared_data("mol/traj/tem1/tem1_water_40ps.gro")));
  if (trajectory) d.attach_trajectory(test::shared_data("mol/traj/tem1/tem1_water_40ps.xtc"));
  return d;
}

// Minimum-image distance of a to b in an orthorhombic-or-not cell, by trying the 27 neighbours.
double periodic_distance(const glm::dvec3& a, const glm::dvec3& b, const glm::dmat3& m, const glm::dmat3& minv) {
  const glm::dvec3 f = minv * (a - b);
  const glm::dvec3 d0 = m * (f - glm::round(f));
  double best = glm::length(d0);
  for (int i = -1; i <= 1; ++i)
    for (int j = -1; j <= 1; ++j)
      for (int k = -1; k <= 1; ++k) best = std::min(best, glm::length(d0 + m * glm::dvec3(i, j, k)));
  return best;
}

}  // namespace

TEST(SolventFilterLayer, SettingsRoundTripThroughTheSession) {
  auto dir = test::case_dir("solvent_filter_layer");
  json s = {{"format", "tessera-session"}, {"version", 1}, {"workspace", "mol"},
            {"mol", {{"documents", {{{"path", test::shared_data("mol/traj/tem1/tem1_water_40ps.gro").string()},
                                     {"representations", {{{"type", "solvent_filter"}, {"use_distance", true}, {"distance", 2.5},
                                                           {"use_radius", true}, {"radius_lo", 0.5}, {"radius_hi", 3.0},
                                                           {"combine", "any_of"}, {"coloring", "two_colour"}, {"split", 1.0},
                                                           {"selection", "resid 200 to 5000"}, {"plugin", 7}}}}}}}}}};
  std::ofstream(dir / "filter.json") << s.dump();
  Workbench wb;
  wb.load_session(dir / "filter.json");
  auto& d = dynamic_cast<MoleculeDocument&>(*wb.workspace(WorkspaceKind::mol).documents.at(0));
  auto* l = d.layers().find_as<SolventFilterLayer>();
  ASSERT_TRUE(l);
  EXPECT_FLOAT_EQ(l->representation().distance, 2.5f);
  EXPECT_TRUE(l->representation().use_radius);
  EXPECT_EQ(l->representation().combine, FilterJoin::any_of);
  EXPECT_EQ(l->representation().coloring, FilterColoring::two_colour);
  EXPECT_EQ(l->representation().selection, "resid 200 to 5000");
  const json saved = l->save();
  EXPECT_EQ(saved["plugin"], 7) << "unknown keys pass through";
  EXPECT_EQ(saved["type"], "solvent_filter");
  json bad = saved;
  bad["distance"] = -1;
  try {
    l->apply_settings(bad);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("distance"), std::string::npos) << e.what();
  }
  bad = saved;
  bad["selection"] = "resid 1 to";
  EXPECT_THROW(l->apply_settings(bad), Error);
  EXPECT_EQ(l->representation().selection, "resid 200 to 5000") << "a failed load leaves the settings";
}

TEST(SolventFilterLayer, DrawsExactlyTheAtomsOfThePassingMolecules) {
  Workbench wb;
  MoleculeDocument& d = open_tem1(wb, false);
  SolventFilterLayer& l = add_filter(d);
  l.representation().distance = 3.0f;
  l.touch();
  const LayerBatches& b = l.batches();
  ASSERT_TRUE(l.stats().status.ok()) << l.stats().status.message;
  const auto& r = l.result();
  const mol::Molecule& m = d.molecule();
  EXPECT_EQ(l.stats().solvent_molecules, r.molecules.size());
  EXPECT_GT(r.passed_count, 100u);
  EXPECT_LT(r.passed_count, r.molecules.size() / 2);
  std::size_t atoms = 0;
  for (std::size_t k = 0; k < r.molecules.size(); ++k)
    if (r.passed[k]) atoms += m.residues[r.molecules[k]].atom_count;
  ASSERT_EQ(b.spheres.size(), 1u);
  EXPECT_EQ(b.spheres[0].center_radius.size(), atoms);
  // Brute force on every 25th candidate: passes iff an atom is within 3 Å of a protein atom's surface.
  mol::Box box;
  box.present = m.has_cell;
  box.lengths = {m.cell_lengths.x, m.cell_lengths.y, m.cell_lengths.z};
  box.angles_deg = {m.cell_angles_deg.x, m.cell_angles_deg.y, m.cell_angles_deg.z};
  std::vector<std::uint32_t> protein;
  for (std::uint32_t a = 0; a < m.atom_count(); ++a)
    if (m.classification[a] == mol::AtomClass::protein) protein.push_back(a);
  ASSERT_GT(protein.size(), 3000u);
  ASSERT_TRUE(box.present);
  const glm::dmat3 cell(box.matrix()), cell_inv = glm::inverse(cell);
  std::size_t checked = 0;
  for (std::size_t k = 0; k < r.molecules.size(); k += 25) {
    const mol::Residue& res = m.residues[r.molecules[k]];
    double best = 1e30;
    for (std::uint32_t a = res.first_atom; a < res.first_atom + res.atom_count; ++a)
      for (std::uint32_t p : protein)
        best = std::min(best, periodic_distance(glm::dvec3(m.positions[a]), glm::dvec3(m.positions[p]), cell, cell_inv) - m.radius[p]);
    if (std::abs(best - 3.0) < 1e-3) continue;  // on the boundary: float rounding decides
    EXPECT_EQ(bool(r.passed[k]), best <= 3.0) << "molecule " << res.resid << " at " << best << " Å";
    ++checked;
  }
  EXPECT_GT(checked, 300u);
}

TEST(SolventFilterLayer, FollowsThePlayerAndColoursByTheValue) {
  Workbench wb;
  MoleculeDocument& d = open_tem1(wb, true);
  SolventFilterLayer& l = add_filter(d);
  l.representation().distance = 2.5f;
  l.representation().coloring = FilterColoring::gradient;
  l.touch();
  (void)l.batches();
  const std::size_t before = l.stats().evaluations;
  std::vector<std::size_t> passed;
  for (std::size_t f : {1u, 2u, 3u}) {
    d.player()->set_frame(f);
    const LayerBatches& b = l.batches();
    ASSERT_TRUE(l.stats().status.ok()) << l.stats().status.message;
    EXPECT_EQ(l.stats().frame, f);
    // The layer's result is the library's on the frame shown.
    const mol::SolventFilterResult direct = mol::filter_solvent(d.molecule(), d.player()->current(), nullptr, to_filter_params(l.representation()));
    EXPECT_EQ(l.result().passed, direct.passed) << "frame " << f;
    passed.push_back(l.result().passed_count);
    // The nearest molecule is the bluest, the farthest the reddest.
    const auto& r = l.result();
    std::size_t lo = 0, hi = 0;
    for (std::size_t k = 0; k < r.value.size(); ++k) {
      if (!r.passed[k]) continue;
      if (!r.passed[lo] || r.value[k] < r.value[lo]) lo = k;
      if (!r.passed[hi] || r.value[k] > r.value[hi]) hi = k;
    }
    std::size_t sphere = 0;
    Rgba c_lo = 0, c_hi = 0;
    for (std::size_t k = 0; k < r.molecules.size(); ++k) {
      if (!r.passed[k]) continue;
      if (k == lo) c_lo = b.spheres[0].colors[sphere];
      if (k == hi) c_hi = b.spheres[0].colors[sphere];
      sphere += d.molecule().residues[r.molecules[k]].atom_count;
    }
    EXPECT_EQ(c_lo, ramp_color(Ramp::blue_white_red, 0.0));
    EXPECT_EQ(c_hi, ramp_color(Ramp::blue_white_red, 1.0));
  }
  EXPECT_EQ(l.stats().evaluations, before + 3) << "one evaluation per frame drawn";
  (void)l.batches();
  EXPECT_EQ(l.stats().evaluations, before + 3) << "the same frame is not evaluated again";
  EXPECT_FALSE(passed[0] == passed[1] && passed[1] == passed[2]) << "the waters move between frames";
}

TEST(SolventFilterLayer, SpeedNeedsConsecutiveFrames) {
  Workbench wb;
  MoleculeDocument& d = open_tem1(wb, true);
  SolventFilterLayer& l = add_filter(d);
  l.representation().use_distance = false;
  l.representation().use_speed = true;
  l.representation().speed_lo = 0.0f;
  l.representation().speed_hi = 1000.0f;
  l.touch();
  d.player()->set_frame(4);
  (void)l.batches();
  EXPECT_EQ(l.stats().passed, 0u) << "no previous frame: the speed is unknown";
  d.player()->set_frame(5);
  (void)l.batches();
  EXPECT_EQ(l.stats().passed, l.stats().solvent_molecules) << "every speed lies in [0, 1000] Å/ps";
  d.player()->set_frame(9);
  (void)l.batches();
  EXPECT_EQ(l.stats().passed, 0u) << "a jump drops the previous frame";
}

TEST(SolventFilterLayer, BadCriteriaShowAnErrorAndDrawNothing) {
  Workbench wb;
  MoleculeDocument& d = open_tem1(wb, false);
  SolventFilterLayer& l = add_filter(d);
  l.representation().use_charge = true;  // a GRO file has no charges
  l.touch();
  const LayerBatches& b = l.batches();
  EXPECT_FALSE(l.stats().status.ok());
  EXPECT_NE(l.stats().status.message.find("charge"), std::string::npos) << l.stats().status.message;
  EXPECT_TRUE(b.spheres.empty());
  l.representation().use_charge = false;
  l.representation().radius_lo = 3.0f;
  l.representation().radius_hi = 1.0f;
  l.representation().use_radius = true;
  l.touch();
  (void)l.batches();
  EXPECT_FALSE(l.stats().status.ok()) << "an empty interval";
  l.representation().use_radius = false;
  l.touch();
  (void)l.batches();
  EXPECT_TRUE(l.stats().status.ok()) << l.stats().status.message;
  EXPECT_FALSE(l.batches().spheres.empty());
}

TEST(SolventFilterLayer, DrawsEachMoleculeBesideTheProteinNotAtItsWrappedPlace) {
  Workbench wb;
  MoleculeDocument& d = open_tem1(wb, true);
  d.player()->set_frame(150);  // the golden's frame: the file puts some shell waters across the box
  SolventFilterLayer& l = add_filter(d);
  l.representation().distance = 3.0f;
  const mol::Molecule& m = d.molecule();
  std::vector<glm::vec3> protein;
  for (std::uint32_t a = 0; a < m.atom_count(); ++a)
    if (m.classification[a] == mol::AtomClass::protein) protein.push_back(d.positions()[a]);
  const SpatialGrid grid(protein, 4.0f);
  // Plain (not periodic) distance of each drawn atom to the protein atoms: a water of the first
  // shell lies within 3 Å + the largest protein radius (2 Å) + its O-H bond of a protein centre.
  auto far_atoms = [&](const LayerBatches& b) {
    std::size_t far = 0;
    for (const glm::vec4& c : b.spheres.at(0).center_radius)
      far += !grid.any_within(glm::vec3(glm::dvec3(glm::vec3(c)) + d.origin()), 6.1f);
    return far;
  };
  l.representation().beside_protein = false;
  l.touch();
  const std::size_t wrapped = far_atoms(l.batches());
  EXPECT_GT(wrapped, 30u) << "frame 150 has shell waters wrapped to the far side of the cell";
  l.representation().beside_protein = true;
  l.touch();
  EXPECT_EQ(far_atoms(l.batches()), 0u);
  EXPECT_EQ(l.batches().spheres[0].center_radius.size(), [&] {
    std::size_t n = 0;
    for (std::size_t k = 0; k < l.result().molecules.size(); ++k)
      if (l.result().passed[k]) n += m.residues[l.result().molecules[k]].atom_count;
    return n;
  }()) << "the same atoms, moved by whole cell vectors";
}
