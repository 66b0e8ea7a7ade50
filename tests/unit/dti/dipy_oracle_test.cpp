// dipy 1.6 as the oracle (tests/scripts/dti_dipy_oracle.py) on small_64D: the WLS fit of the same
// DWI agrees with dipy's tensors and FA, and tracking in the dipy-compatible mode from dipy's
// seeds follows dipy's LocalTracking streamlines. The DWI is rebuilt from the oracle's dump, so
// the test does not depend on the file readers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

#include "run_command.hpp"
#include "test_paths.hpp"
#include "tessera/dti/tensor_field.hpp"
#include "tessera/dti/tensor_fit.hpp"
#include "tessera/dti/tensor_math.hpp"
#include "tessera/dti/tracking.hpp"

namespace tessera::dti {
namespace {

struct Oracle {
  DwiVolume dwi;
  std::vector<int> mask;
  std::vector<Eigen::Matrix3d> tensors;  // voxel frame
  std::vector<double> fa;
  std::vector<Eigen::Vector3d> seeds;
  std::vector<Eigen::Vector3d> seed_voxels;  // as dipy computed them from the world seeds
  std::vector<std::vector<Eigen::Vector3d>> streamlines;
};

bool load(const std::filesystem::path& dir, Oracle& o) {
  std::ifstream d(dir / "dwi.txt"), t(dir / "tensors.txt"), s(dir / "streamlines.txt");
  if (!d || !t || !s) return false;
  DwiVolume& w = o.dwi;
  d >> w.grid.dims[0] >> w.grid.dims[1] >> w.grid.dims[2] >> w.volume_count;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) d >> w.grid.voxel_to_world(r, c);
  w.bvals.resize(w.volume_count);
  w.bvecs.resize(w.volume_count);
  for (auto& b : w.bvals) d >> b;
  for (auto& g : w.bvecs) d >> g.x() >> g.y() >> g.z();
  w.signal.resize(w.grid.voxel_count() * w.volume_count);
  for (auto& v : w.signal) d >> v;
  for (std::size_t v = 0; v < w.grid.voxel_count(); ++v) {
    int m;
    double c[6], fa;
    t >> m >> c[0] >> c[1] >> c[2] >> c[3] >> c[4] >> c[5] >> fa;
    Eigen::Matrix3d q;
    q << c[0], c[1], c[2], c[1], c[3], c[4], c[2], c[4], c[5];
    o.mask.push_back(m);
    o.tensors.push_back(q);
    o.fa.push_back(fa);
  }
  std::string word;
  while (s >> word) {
    Eigen::Vector3d seed;
    std::size_t n;
    Eigen::Vector3d vox;
    s >> seed.x() >> seed.y() >> seed.z() >> n >> vox.x() >> vox.y() >> vox.z();
    o.seeds.push_back(seed);
    o.seed_voxels.push_back(vox);
    o.streamlines.emplace_back(n);
    for (auto& p : o.streamlines.back()) s >> p.x() >> p.y() >> p.z();
  }
  return bool(d) && bool(t);
}

std::vector<Eigen::Vector3d> resample(const std::vector<Eigen::Vector3d>& line, int n) {
  std::vector<double> arc{0};
  for (std::size_t i = 1; i < line.size(); ++i) arc.push_back(arc.back() + (line[i] - line[i - 1]).norm());
  std::vector<Eigen::Vector3d> out;
  for (int k = 0; k < n; ++k) {
    const double s = arc.back() * k / (n - 1);
    const std::size_t i = std::min<std::size_t>(std::upper_bound(arc.begin(), arc.end(), s) - arc.begin(), line.size() - 1);
    if (i == 0) { out.push_back(line[0]); continue; }
    const double len = arc[i] - arc[i - 1];
    const double f = len > 0 ? (s - arc[i - 1]) / len : 0.0;
    out.push_back(line[i - 1] + f * (line[i] - line[i - 1]));
  }
  return out;
}

/// Mean distance between corresponding points of the two resampled lines, either orientation.
double mean_distance(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b) {
  const int n = 32;
  const auto ra = resample(a, n), rb = resample(b, n);
  double direct = 0, flipped = 0;
  for (int k = 0; k < n; ++k) {
    direct += (ra[k] - rb[k]).norm();
    flipped += (ra[k] - rb[n - 1 - k]).norm();
  }
  return std::min(direct, flipped) / n;
}

class DipyOracle : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (test::run_command("/usr/bin/python3 -c 'import dipy, nibabel'").rc != 0) return;
    // ctest runs each case in its own process, possibly in parallel: one folder per process.
    const auto dir = test::out_dir("dti_dipy/" + std::to_string(::getpid()));
    const std::string cmd = "/usr/bin/python3 " + test::shell_quoted(test::source_dir("tests/scripts/dti_dipy_oracle.py").string()) +
                            " " + test::shell_quoted(test::shared_data("dti/dipy_small_64D").string()) + " " +
                            test::shell_quoted(dir.string());
    const auto r = test::run_command(cmd);
    if (r.rc != 0) {
      error_ = r.err;
      return;
    }
    oracle_ = new Oracle;
    if (!load(dir, *oracle_)) {
      error_ = "cannot read the oracle's files in " + dir.string();
      delete oracle_;
      oracle_ = nullptr;
    }
  }
  void SetUp() override {
    if (!std::filesystem::exists(test::shared_data("dti/dipy_small_64D/small_64D.nii"))) GTEST_SKIP() << "no small_64D data";
    if (!oracle_ && error_.empty()) GTEST_SKIP() << "dipy or nibabel missing for /usr/bin/python3";
    ASSERT_NE(oracle_, nullptr) << error_;
  }
  static Oracle* oracle_;
  static std::string error_;
};
Oracle* DipyOracle::oracle_ = nullptr;
std::string DipyOracle::error_;

/// The fit as dipy does it: zero values clamped to min_signal, eigenvalues clamped rather than rejected.
TensorFitParams dipy_fit() {
  TensorFitParams p;
  p.reject_zero_signal = false;
  p.clamp_eigenvalues = true;
  return p;
}

TEST_F(DipyOracle, WlsFitMatchesDipyTensorsAndFa) {
  const Oracle& o = *oracle_;
  for (const bool like_dipy : {false, true}) {
  const TensorFitResult fit = fit_tensors(o.dwi, like_dipy ? dipy_fit() : TensorFitParams{});
  ASSERT_TRUE(fit.status.ok()) << fit.status.message;
  const Eigen::Matrix3d rot = o.dwi.grid.rotation();
  std::size_t compared = 0, tensor_ok = 0, fa_ok = 0, dipy_in = 0;
  double worst_tensor = 0, worst_fa = 0;
  for (std::size_t v = 0; v < o.tensors.size(); ++v) {
    dipy_in += o.mask[v];
    if (!o.mask[v] || !fit.volume.mask[v]) continue;
    ++compared;
    const Eigen::Matrix3d ref = rot * o.tensors[v] * rot.transpose();
    const double e = (fit.volume.tensors[v].matrix() - ref).norm() / ref.norm();
    const double fa = fractional_anisotropy(eigensystem(fit.volume.tensors[v]).values);
    worst_tensor = std::max(worst_tensor, e);
    worst_fa = std::max(worst_fa, std::abs(fa - o.fa[v]));
    tensor_ok += e < 1e-3;
    fa_ok += std::abs(fa - o.fa[v]) < 1e-4;
  }
  std::printf("%s: dipy mask %zu, tessera fitted %zu (clamped %zu), rejected %zu (signal %zu); compared %zu: tensors within "
              "1e-3 %zu (worst %.2e), FA within 1e-4 %zu (worst %.2e)\n",
              like_dipy ? "dipy-like fit" : "default fit", dipy_in, fit.fitted_voxels, fit.clamped_voxels, fit.rejected_voxels,
              fit.rejected_signal, compared, tensor_ok, worst_tensor, fa_ok, worst_fa);
  EXPECT_EQ(fit.masked_in_voxels, dipy_in);
  EXPECT_EQ(fit.fitted_voxels + fit.rejected_voxels, dipy_in);
  if (like_dipy) {
    EXPECT_EQ(compared, dipy_in);  // every voxel, as dipy
    EXPECT_EQ(fit.clamped_voxels, 28u);
  } else {
    EXPECT_EQ(fit.rejected_signal, 4u);  // the 4 voxels with a zero DWI value
    EXPECT_GE(compared, 960u);
  }
  EXPECT_EQ(tensor_ok, compared);
  EXPECT_EQ(fa_ok, compared);
  }
}

TEST_F(DipyOracle, DipyModeTrackingFollowsDipyStreamlines) {
  const Oracle& o = *oracle_;
  const TensorFitResult fit = fit_tensors(o.dwi, dipy_fit());
  ASSERT_TRUE(fit.status.ok());
  // dipy's world-to-voxel round trip leaves the voxel-centre seeds 1e-16 either side of the
  // integer; on the grid's outer faces that sign decides whether EuDX has the 8 neighbours it
  // needs. Seeds are placed on dipy's side of the integer (1e-6 voxel) so both start alike.
  SeedSpec seeds;
  seeds.kind = SeedSpec::Kind::points;
  std::size_t nudged = 0;
  for (const Eigen::Vector3d& v : o.seed_voxels) {
    Eigen::Vector3d ijk = v;
    for (int a = 0; a < 3; ++a) {
      const double r = std::round(v[a]);
      if (v[a] != r && std::abs(v[a] - r) < 1e-9) {
        ijk[a] = r + (v[a] > r ? 1e-6 : -1e-6);
        ++nudged;
      }
    }
    seeds.points.push_back(o.dwi.grid.to_world(ijk));
  }
  std::printf("seed coordinates placed on dipy's side of the voxel centre: %zu\n", nudged);
  const TrackingResult r = track_streamlines(fit.volume, seeds, dipy_compatible_params());
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  std::vector<long> track_of(o.seeds.size(), -1);
  for (std::size_t t = 0; t < r.seed_of.size(); ++t) track_of[r.seed_of[t]] = long(t);
  const double voxel = o.dwi.grid.spacing().minCoeff();
  std::size_t close = 0, same_count = 0;
  std::vector<double> distances;
  for (std::size_t s = 0; s < o.seeds.size(); ++s) {
    const auto& ref = o.streamlines[s];
    std::vector<Eigen::Vector3d> ours;
    if (track_of[s] >= 0)
      for (auto k = r.tracks.offsets[track_of[s]]; k < r.tracks.offsets[track_of[s] + 1]; ++k)
        ours.push_back(r.tracks.points[k].cast<double>());
    if (ours.empty()) ours.push_back(o.seeds[s]);  // rejected as a single point, as dipy's seed-only lines
    same_count += ours.size() == ref.size();
    const double d = (ref.size() == 1 && ours.size() == 1) ? (ref[0] - ours[0]).norm() : mean_distance(ours, ref);
    distances.push_back(d / voxel);
    if (std::getenv("DTI_DEBUG") && d >= 0.5 * voxel) {
      const Eigen::Vector3d ijk = o.dwi.grid.to_voxel(o.seeds[s]);
      std::printf("seed %zu ijk %.2f %.2f %.2f dipy %zu ours %zu stops %s %s d %.3f\n", s, ijk.x(), ijk.y(), ijk.z(), ref.size(),
                  ours.size(), track_of[s] >= 0 ? to_string(r.stops[track_of[s]].backward) : "-",
                  track_of[s] >= 0 ? to_string(r.stops[track_of[s]].forward) : "-", d / voxel);
    }
    close += d < 0.5 * voxel;
  }
  std::sort(distances.begin(), distances.end());
  const double fraction = double(close) / double(o.seeds.size());
  std::printf("dipy streamlines %zu, tessera tracks %zu (+%zu single-point); same point count %zu; mean distance < 0.5 voxel: %.4f; "
              "distance median %.4f, 95th percentile %.4f, max %.4f voxel\n",
              o.streamlines.size(), r.tracks.track_count(), r.stats.rejected_short, same_count, fraction,
              distances[distances.size() / 2], distances[distances.size() * 95 / 100], distances.back());
  EXPECT_EQ(o.streamlines.size(), o.seeds.size());
  EXPECT_GE(fraction, 0.95);
  for (const auto& q : r.tracks.points) EXPECT_TRUE(q.allFinite());
}

}  // namespace
}  // namespace tessera::dti
