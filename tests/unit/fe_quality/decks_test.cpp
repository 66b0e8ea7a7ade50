// Quality of the real decks in /work/shared/data/fe against the README's independent reference
// values and against VTK's vtkMeshQuality on every element.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tessera/fe/quality/quality.hpp"
#include "tessera/fe/quality/quality_report.hpp"
#include "tessera/io/fe/fe_io.hpp"
#include "test_paths.hpp"
#include "vtk_oracle.hpp"

using namespace tessera;
using namespace tessera::fe;

namespace {

const char* const decks[] = {"pynastran__wingbox_stitched_together-000.bdf", "pynastran__ISat_Dploy_Sm.dat",
                             "pynastran__W1000BOstat.dat", "pynastran__a101x.dat", "pydyna__beer_can_mesh.k",
                             "cgal__mech-holes-shark.off"};

FeModel read(const std::string& name) { return io::read_fe_model(test::shared_data("fe/" + name)); }

double max_of(std::span<const double> v) { return *std::max_element(v.begin(), v.end()); }
double quad_min(const FeModel& m, const QualityField& f, Metric k) {
  double r = INFINITY;
  for (std::size_t s = 0; s < m.shell_count(); ++s)
    if (m.shell_corner_count(s) == 4) r = std::min(r, f[k][s]);
  return r;
}
double quad_max(const FeModel& m, const QualityField& f, Metric k) {
  double r = -INFINITY;
  for (std::size_t s = 0; s < m.shell_count(); ++s)
    if (m.shell_corner_count(s) == 4) r = std::max(r, f[k][s]);
  return r;
}

}  // namespace

TEST(DeckQuality, WingboxQuadsAreRectangles) {
  const FeModel m = read(decks[0]);
  const QualityResult r = compute_quality(m);
  EXPECT_EQ(r.quad_count, 2464);
  EXPECT_NEAR(quad_min(m, r.field, Metric::min_angle), 90.0, 1e-3);
  EXPECT_NEAR(quad_max(m, r.field, Metric::max_angle), 90.0, 1e-3);
  EXPECT_LT(quad_max(m, r.field, Metric::warping), 1e-3);
  EXPECT_LT(quad_max(m, r.field, Metric::skew), 1e-4);
  EXPECT_EQ(r.hard_failing_counts[int(Metric::warping)], 0);
  EXPECT_EQ(r.hard_failing_counts[int(Metric::min_angle)], 0);
}

// Holds only when the reader resolves the CORD2R systems of every GRID (CP); in local coordinates
// the panels look warped.
TEST(DeckQuality, ISatPanelsAreFlatOnceCoordinateSystemsAreResolved) {
  const FeModel m = read(decks[1]);
  const QualityResult r = compute_quality(m);
  EXPECT_EQ(r.quad_count, 4580);
  EXPECT_EQ(r.tria_count, 32);
  EXPECT_LE(max_of(r.field[Metric::warping]), 2.3 + 0.05);
  EXPECT_GT(max_of(r.field[Metric::warping]), 2.0);
}

TEST(DeckQuality, W1000BOstatMaxWarpAndMinAngleMatchReference) {
  const FeModel m = read(decks[2]);
  const QualityResult r = compute_quality(m);
  EXPECT_EQ(r.quad_count, 5641);
  EXPECT_EQ(r.tria_count, 99);
  const QualityReport rep = build_quality_report(m, r);
  EXPECT_NEAR(rep.criteria[int(Metric::warping)].worst, 38.0, 0.5);
  // The README's 25 deg is over the quads; the triangles go down to 12 deg.
  EXPECT_NEAR(quad_min(m, r.field, Metric::min_angle), 25.0, 0.5);
  EXPECT_NEAR(quad_max(m, r.field, Metric::warping), 38.0, 0.5);
  EXPECT_EQ(rep.criteria[int(Metric::warping)].hard_failing_count, 0);  // 38 deg < 45 deg
  EXPECT_GT(rep.criteria[int(Metric::warping)].target_failing_count, 0);
  EXPECT_EQ(rep.parts.size(), m.part_count());
  int sum = 0;
  for (const PartQuality& p : rep.parts) sum += p.shell_count;
  EXPECT_EQ(sum, rep.shell_count);
}

TEST(VtkOracle, EveryDeckMatchesVerdict) {
  std::vector<std::array<glm::dvec3, 4>> quads;
  std::vector<std::array<glm::dvec3, 3>> trias;
  for (const char* d : decks) {
    const FeModel m = read(d);
    const auto pos = m.node_positions();
    for (std::size_t s = 0; s < m.shell_count(); ++s) {
      const auto c = m.shell_corners(s);
      if (c[3] < 0) trias.push_back({pos[c[0]], pos[c[1]], pos[c[2]]});
      else quads.push_back({pos[c[0]], pos[c[1]], pos[c[2]], pos[c[3]]});
    }
  }
  EXPECT_EQ(quads.size(), 2464u + 4580 + 5641 + 42 + 3320);  // README shell counts
  EXPECT_EQ(trias.size(), 32u + 99 + 1 + 10192);
  EXPECT_EQ(test::compare_with_vtk(quads, trias, "decks"), 0);
}
