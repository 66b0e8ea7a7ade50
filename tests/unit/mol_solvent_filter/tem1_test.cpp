// The distance filter on TEM-1 in water (29,616 atoms, 8,500 waters, a rhombic-dodecahedron cell):
// bracketed by the selection language's periodic `within`, and its time per frame.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "tessera/io/mol/structure.hpp"
#include "tessera/io/traj/open_trajectory.hpp"
#include "tessera/mol/selection/selection.hpp"
#include "tessera/mol/solvent/filters.hpp"

namespace tessera::mol {
namespace {

const std::filesystem::path kDir = std::filesystem::path(TESSERA_SHARED_DATA_DIR) / "mol/traj/tem1";

std::vector<std::uint8_t> residue_hit(const Molecule& m, const std::vector<std::uint32_t>& atoms) {
  std::vector<std::uint8_t> hit(m.residue_count(), 0);
  for (auto a : atoms) hit[m.residue[a]] = 1;
  return hit;
}

TEST(SolventFilterTem1, BracketedByPeriodicWithinAndFast) {
  if (!std::filesystem::exists(kDir / "tem1_water.pqr")) GTEST_SKIP() << "no shared TEM-1 data";
  io::StructureReadParams rp;
  rp.compute_secondary = false;
  const Molecule m = io::read_structure(kDir / "tem1_water.pqr", rp);
  auto reader = io::open_trajectory(kDir / "tem1_water_40ps.xtc", m.atom_count());
  float rmax = 0.0f;
  for (std::size_t i = 0; i < m.atom_count(); ++i)
    if (m.classification[i] == AtomClass::protein) rmax = std::max(rmax, m.radius[i]);
  const double d = 3.0;
  SolventFilterParams p;
  p.distance = d;
  p.max_threads = 2;
  p.include_ions = false;
  SolventFilter filter(m, p);
  ASSERT_GT(filter.params().distance.value(), 0.0);
  // Any water atom within d of a protein atom's centre is within d of its surface; any within d
  // of the surface is within d + rmax of a centre.
  const Selection inner("water and within 3 of protein");
  const Selection outer("water and within " + std::to_string(d + rmax + 1e-3) + " of protein");
  Frame frame;
  double total = 0.0, worst = 0.0;
  std::size_t frames = 0;
  for (std::size_t f = 0; f < reader->frame_count(); f += 10, ++frames) {
    reader->read_frame(f, frame);
    frame.index = f;
    const auto t0 = std::chrono::steady_clock::now();
    const SolventFilterResult& r = filter.update(frame);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    total += s;
    worst = std::max(worst, s);
    ASSERT_GT(r.molecules.size(), 8000u);
    const auto in = residue_hit(m, inner.evaluate(m, frame.positions, &frame.box));
    const auto out = residue_hit(m, outer.evaluate(m, frame.positions, &frame.box));
    std::size_t strictly_between = 0;
    for (std::size_t k = 0; k < r.molecules.size(); ++k) {
      const std::uint32_t res = r.molecules[k];
      if (in[res]) {
        EXPECT_TRUE(r.passed[k]) << "frame " << f << " resid " << m.residues[res].resid;
      }
      if (r.passed[k]) {
        EXPECT_TRUE(out[res]) << "frame " << f << " resid " << m.residues[res].resid;
      }
      strictly_between += r.passed[k] && !in[res];
    }
    EXPECT_GT(strictly_between, 0u) << "the radii must matter";
    EXPECT_GT(r.passed_count, 900u);
    EXPECT_LT(r.passed_count, 1500u);
  }
  std::printf("TEM-1 distance filter (3 Å, 2 threads): %.2f ms mean, %.2f ms max over %zu frames\n", total / frames * 1e3,
              worst * 1e3, frames);
  // Timings are printed for the record, not asserted: figures belong in docs/performance.md.
}

}  // namespace
}  // namespace tessera::mol
