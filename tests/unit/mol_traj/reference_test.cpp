// Every trajectory in the shared data, frame by frame, against MDAnalysis (its XTC/TRR reader is
// xdrfile, its DCD reader VMD's libdcd): positions and box to 1e-3 Å.
#include <cmath>

#include "oracle.hpp"
#include "tessera/io/traj/open_trajectory.hpp"
#include "tessera/mol/analysis/align.hpp"
#include "tessera/mol/analysis/rmsd.hpp"
#include "tessera/mol/analysis/rmsf.hpp"

namespace tessera {
namespace {

io::TrajectoryOpenOptions test_cache() {
  io::TrajectoryOpenOptions o;
  o.cache_dir = test::out_dir("mol_traj_index");
  return o;
}

TEST(TrajReference, EveryFileMatchesMDAnalysisOnEveryFrame) {
  auto manifest = test::oracle_manifest();
  ASSERT_TRUE(manifest.contains("cases"));
  ASSERT_GE(manifest["cases"].size(), 18u);
  for (const auto& c : manifest["cases"]) {
    const std::string name = c["name"];
    SCOPED_TRACE(name);
    std::int32_t natoms = 0;
    auto ref = test::load_reference(c["reference"], natoms);
    ASSERT_FALSE(ref.empty());
    auto reader = io::open_trajectory(std::string(c["path"]), std::size_t(natoms), test_cache());
    EXPECT_TRUE(reader->status().ok()) << reader->status().message;
    ASSERT_EQ(reader->frame_count(), ref.size());
    mol::Frame f;
    double worst = 0, worst_box = 0;
    for (std::size_t i = 0; i < ref.size(); ++i) {
      reader->read_frame(i, f);
      ASSERT_EQ(f.index, i);
      ASSERT_EQ(f.positions.size(), std::size_t(natoms));
      for (std::size_t a = 0; a < f.positions.size(); ++a)
        for (int k = 0; k < 3; ++k) worst = std::max(worst, double(std::abs(f.positions[a][k] - ref[i].xyz[3 * a + k])));
      const bool ref_box = ref[i].box[0] > 0;
      ASSERT_EQ(f.box.present, ref_box) << "frame " << i;
      if (ref_box)
        for (int k = 0; k < 3; ++k) {
          worst_box = std::max(worst_box, double(std::abs(f.box.lengths[k] - ref[i].box[k])));
          worst_box = std::max(worst_box, double(std::abs(f.box.angles_deg[k] - ref[i].box[3 + k])));
        }
      if (!c.value("time_tolerance_skip", false)) {
        EXPECT_NEAR(f.time_ps, ref[i].time, 1e-4 * std::max(1.0, std::abs(ref[i].time))) << "frame " << i;
      }
    }
    EXPECT_LE(worst, 1e-3) << "largest coordinate difference, Å";
    EXPECT_LE(worst_box, 1e-3) << "largest box length (Å) / angle (deg) difference";
  }
}

TEST(TrajReference, RmsdAndRmsfMatchMDAnalysis) {
  auto manifest = test::oracle_manifest();
  ASSERT_TRUE(manifest.contains("analyses"));
  for (const auto& a : manifest["analyses"]) {
    SCOPED_TRACE(std::string(a["label"]));
    auto reader = io::open_trajectory(std::string(a["path"]), 0, test_cache());
    mol::RmsdParams rp;
    rp.selection = a["selection"].get<std::vector<std::uint32_t>>();
    auto rmsd = mol::rmsd_over_time(*reader, rp, Progress::none());
    ASSERT_TRUE(rmsd.status.ok()) << rmsd.status.message;
    auto want = a["rmsd"].get<std::vector<double>>();
    ASSERT_EQ(rmsd.rmsd_angstrom.size(), want.size());
    for (std::size_t i = 0; i < want.size(); ++i) EXPECT_NEAR(rmsd.rmsd_angstrom[i], want[i], 1e-3) << "frame " << i;
    EXPECT_NEAR(rmsd.rmsd_angstrom[0], 0.0, 1e-4);

    mol::RmsfParams fp;
    fp.atoms = a["ca"].get<std::vector<std::uint32_t>>();
    auto raw = mol::rmsf(*reader, fp, Progress::none());
    ASSERT_TRUE(raw.status.ok()) << raw.status.message;
    auto want_raw = a["rmsf_nofit"].get<std::vector<double>>();
    ASSERT_EQ(raw.rmsf_angstrom.size(), want_raw.size());
    for (std::size_t i = 0; i < want_raw.size(); ++i) EXPECT_NEAR(raw.rmsf_angstrom[i], want_raw[i], 1e-3) << "atom " << i;

    fp.fit_selection = rp.selection;
    auto fit = mol::rmsf(*reader, fp, Progress::none());
    ASSERT_TRUE(fit.status.ok()) << fit.status.message;
    auto want_fit = a["rmsf_fit"].get<std::vector<double>>();
    ASSERT_EQ(fit.rmsf_angstrom.size(), want_fit.size());
    for (std::size_t i = 0; i < want_fit.size(); ++i) EXPECT_NEAR(fit.rmsf_angstrom[i], want_fit[i], 1e-3) << "atom " << i;
    EXPECT_EQ(fit.frame_count, reader->frame_count());

    fp.fit_to_average = true;
    auto avg = mol::rmsf(*reader, fp, Progress::none());
    ASSERT_TRUE(avg.status.ok()) << avg.status.message;
    auto want_avg = a["rmsf_fit_average"].get<std::vector<double>>();
    ASSERT_EQ(avg.rmsf_angstrom.size(), want_avg.size());
    for (std::size_t i = 0; i < want_avg.size(); ++i) EXPECT_NEAR(avg.rmsf_angstrom[i], want_avg[i], 1e-3) << "atom " << i;
  }
}

}  // namespace
}  // namespace tessera
