// TrajectoryPlayer: the frame shown is the file's, interpolation blends neighbours, alignment fits
// every frame rigidly to the first (tem1: Calpha RMSD to frame 0 at most 0.96 A after the fit, from
// the data README), and the clock advances, loops or stops. Selections are cached per text and
// re-evaluated per frame only when they depend on positions.
#include <gtest/gtest.h>

#include <cmath>

#include "tessera/app/molecule_document.hpp"
#include "tessera/app/workbench.hpp"
#include "tessera/io/traj/open_trajectory.hpp"
#include "tessera/mol/selection/selection.hpp"
#include "test_paths.hpp"

using namespace tessera;
using namespace tessera::app;

namespace {

double rmsd(std::span<const glm::vec3> a, std::span<const glm::vec3> b, const std::vector<std::uint32_t>& sel) {
  double sum = 0;
  for (auto i : sel) {
    const glm::dvec3 d = glm::dvec3(a[i]) - glm::dvec3(b[i]);
    sum += glm::dot(d, d);
  }
  return std::sqrt(sum / double(sel.size()));
}

MoleculeDocument& open_md(Workbench& wb) {
  auto& d = dynamic_cast<MoleculeDocument&>(wb.open(test::shared_data("mol/traj/md.gro")));
  d.attach_trajectory(test::shared_data("mol/traj/md.xtc"));
  return d;
}

}  // namespace

TEST(TrajectoryPlayer, ShowsTheFilesFrameAndBlendsBetweenFrames) {
  Workbench wb;
  auto& p = *open_md(wb).player();
  auto reader = io::open_trajectory(test::shared_data("mol/traj/md.xtc"));
  mol::Frame a, b;
  reader->read_frame(20, a);
  reader->read_frame(21, b);
  p.set_frame(20);
  ASSERT_EQ(p.positions().size(), a.positions.size());
  for (std::size_t i = 0; i < a.positions.size(); i += 53) EXPECT_EQ(p.positions()[i], a.positions[i]);
  p.set_frame_interpolated(20, 0.25f);
  for (std::size_t i = 0; i < a.positions.size(); i += 53) {
    const glm::vec3 expect = a.positions[i] + 0.25f * (b.positions[i] - a.positions[i]);
    EXPECT_NEAR(glm::length(p.positions()[i] - expect), 0.0f, 1e-4f) << i;
  }
  const auto rev = p.revision();
  p.set_frame(20);  // back to the exact frame, not the blend
  EXPECT_NE(p.revision(), rev);
  for (std::size_t i = 0; i < a.positions.size(); i += 53) EXPECT_EQ(p.positions()[i], a.positions[i]);
}

TEST(TrajectoryPlayer, ClockAdvancesLoopsAndStops) {
  Workbench wb;
  auto& p = *open_md(wb).player();
  p.advance(1.0);
  EXPECT_EQ(p.frame(), 0u);  // paused: the clock does not move
  p.clock().playing = true;
  p.clock().fps = 10;
  p.advance(0.35);
  EXPECT_EQ(p.frame(), 3u);
  p.set_frame(49);
  p.advance(0.1);  // 0.05 s carried over + 0.1 s: one frame
  EXPECT_EQ(p.frame(), 50u);
  p.advance(0.1);
  EXPECT_EQ(p.frame(), 0u);  // looped
  p.clock().loop = false;
  p.set_frame(50);
  p.advance(0.2);
  EXPECT_EQ(p.frame(), 50u);
  EXPECT_FALSE(p.clock().playing);  // stopped at the end
}

TEST(TrajectoryPlayer, AlignmentFitsEveryFrameToTheFirst) {
  Workbench wb;
  auto& d = dynamic_cast<MoleculeDocument&>(wb.open(test::shared_data("mol/traj/tem1/tem1_water_40ps.gro")));
  d.attach_trajectory(test::shared_data("mol/traj/tem1/tem1_water_40ps.xtc"));
  auto& p = *d.player();
  const auto ca = mol::select(d.molecule(), "name CA");
  ASSERT_GT(ca.size(), 200u);
  p.set_frame(0);
  const std::vector<glm::vec3> first(p.positions().begin(), p.positions().end());
  EXPECT_THROW(p.set_alignment("resname NOPE"), Error);  // fewer than 3 atoms: refused, alignment unchanged
  EXPECT_EQ(p.alignment(), "");
  p.set_alignment("name CA");
  for (std::size_t f : {50u, 120u, 199u}) {
    p.set_frame(f);
    auto reader = io::open_trajectory(test::shared_data("mol/traj/tem1/tem1_water_40ps.xtc"));
    mol::Frame raw;
    reader->read_frame(f, raw);
    const double fitted = rmsd(p.positions(), first, ca), unfitted = rmsd(raw.positions, first, ca);
    EXPECT_LE(fitted, 0.96 + 1e-3) << "frame " << f;
    EXPECT_LE(fitted, unfitted + 1e-6) << "frame " << f;
    // Rigid: distances between atoms are those of the file's frame.
    for (std::size_t k = 0; k + 1 < ca.size(); k += 37) {
      const float dp = glm::length(p.positions()[ca[k]] - p.positions()[ca[k + 1]]);
      const float dr = glm::length(raw.positions[ca[k]] - raw.positions[ca[k + 1]]);
      EXPECT_NEAR(dp, dr, 1e-3f);
    }
  }
}

TEST(SelectionCache, EvaluatesOncePerTextAndPerFrameOnlyWhenPositional) {
  Workbench wb;
  auto& d = open_md(wb);
  const auto n0 = d.selection_evaluations();
  const auto protein = d.require_selection("protein");
  for (int i = 0; i < 5; ++i) (void)d.bounds();  // the frame's bounds do not re-evaluate selections
  EXPECT_EQ(d.require_selection("protein"), protein);
  EXPECT_EQ(protein, mol::select(d.molecule(), "protein"));
  const auto n1 = d.selection_evaluations();
  EXPECT_LE(n1 - n0, 2u);  // "protein" once (and the default layer's "all" at most once)
  d.player()->set_frame(10);
  (void)d.require_selection("protein");
  (void)d.bounds();
  EXPECT_EQ(d.selection_evaluations(), n1);  // not positional: kept across frames
  const std::string near = "water and within 4 of protein";
  const auto at10 = d.require_selection(near);
  EXPECT_EQ(d.selection_evaluations(), n1 + 1);
  (void)d.require_selection(near);
  EXPECT_EQ(d.selection_evaluations(), n1 + 1);
  d.player()->set_frame(40);
  const auto at40 = d.require_selection(near);
  EXPECT_EQ(d.selection_evaluations(), n1 + 2);  // positional: again on the new frame
  EXPECT_EQ(at40, mol::Selection(near).evaluate(d.molecule(), d.positions()));
  EXPECT_NE(at10, at40);  // waters move
}
