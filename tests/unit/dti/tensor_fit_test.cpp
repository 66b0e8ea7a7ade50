// WLS tensor fit on noise-free DWI built from known tensors: exact recovery, rotation into the
// world frame, rejected voxels counted, malformed gradient tables refused.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <random>

#include "dti_test_util.hpp"
#include "tessera/dti/tensor_fit.hpp"
#include "tessera/dti/tensor_math.hpp"

namespace tessera::dti {
namespace {

VolumeGrid grid(int nx, int ny, int nz, const Eigen::Matrix3d& linear = 2.0 * Eigen::Matrix3d::Identity()) {
  VolumeGrid g;
  g.dims = {nx, ny, nz};
  g.voxel_to_world.topLeftCorner<3, 3>() = linear;
  g.voxel_to_world.topRightCorner<3, 1>() = Eigen::Vector3d(-10, 5, 3);
  return g;
}

std::vector<Eigen::Matrix3d> random_tensors(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Eigen::Matrix3d> out;
  for (std::size_t v = 0; v < n; ++v) {
    const Eigen::Matrix3d rot =
        Eigen::AngleAxisd(6.28 * u(rng), Eigen::Vector3d(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5).normalized()).toRotationMatrix();
    const double l3 = 0.1e-3 + 0.4e-3 * u(rng), l2 = l3 + 0.5e-3 * u(rng), l1 = l2 + 1.5e-3 * u(rng);
    out.push_back(test::tensor_from(Eigen::Vector3d(l1, l2, l3), rot));
  }
  return out;
}

double rel_error(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) { return (a - b).norm() / b.norm(); }

TEST(TensorFit, NoiseFreeWlsRecoversTheTensorsExactly) {
  const VolumeGrid g = grid(4, 3, 2);
  const auto truth = random_tensors(g.voxel_count(), 7);
  const TensorFitResult r = fit_tensors(test::synthetic_dwi(g, truth));
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(r.fitted_voxels, g.voxel_count());
  EXPECT_EQ(r.rejected_voxels, 0u);
  double worst = 0;
  for (std::size_t v = 0; v < truth.size(); ++v) worst = std::max(worst, rel_error(r.volume.tensors[v].matrix(), truth[v]));
  EXPECT_LT(worst, 1e-6);
}

TEST(TensorFit, RotatesVoxelFrameTensorsIntoTheWorld) {
  const Eigen::Matrix3d rot = Eigen::AngleAxisd(0.4, Eigen::Vector3d(0.3, -1, 0.5).normalized()).toRotationMatrix();
  const VolumeGrid g = grid(2, 2, 1, rot * Eigen::Vector3d(2, 2, 2.5).asDiagonal());
  const auto truth = random_tensors(g.voxel_count(), 11);
  const TensorFitResult r = fit_tensors(test::synthetic_dwi(g, truth));
  ASSERT_TRUE(r.status.ok());
  for (std::size_t v = 0; v < truth.size(); ++v)
    EXPECT_LT(rel_error(r.volume.tensors[v].matrix(), rot * truth[v] * rot.transpose()), 1e-6) << v;
}

TEST(TensorFit, NanZeroAndNonPositiveVoxelsAreRejectedAndCounted) {
  const VolumeGrid g = grid(5, 1, 1);
  auto truth = random_tensors(g.voxel_count(), 3);
  truth[3] = Eigen::Vector3d(1e-3, 0.5e-3, -0.3e-3).asDiagonal();  // not positive definite
  DwiVolume dwi = test::synthetic_dwi(g, truth);
  const int m = dwi.volume_count;
  dwi.signal[1 * m + 5] = std::numeric_limits<float>::quiet_NaN();
  for (int v = 0; v < m; ++v) dwi.signal[2 * m + v] = 0;  // zero signal
  TensorFitParams p;
  p.mask.assign(g.voxel_count(), 1);  // a user mask keeps the zero voxel selected
  const TensorFitResult r = fit_tensors(dwi, p);
  ASSERT_TRUE(r.status.ok());
  EXPECT_EQ(r.masked_in_voxels, 5u);
  EXPECT_EQ(r.fitted_voxels, 2u);
  EXPECT_EQ(r.rejected_voxels, 3u);
  EXPECT_EQ(r.volume.rejected_voxels, 3u);
  for (std::size_t v : {1u, 2u, 3u}) {
    EXPECT_EQ(r.volume.mask[v], 0) << v;
    EXPECT_EQ(r.volume.tensors[v].matrix().norm(), 0.0) << v;
  }
  for (const auto& t : r.volume.tensors) EXPECT_TRUE(t.finite());
  // Default mask (b0 mean > 0): the zero voxel is outside the mask rather than rejected.
  const TensorFitResult d = fit_tensors(dwi);
  EXPECT_EQ(d.masked_in_voxels, 4u);
  EXPECT_EQ(d.rejected_voxels, 2u);
}

TEST(TensorFit, WrongGradientCountsAreRefusedWithTheReason) {
  const VolumeGrid g = grid(1, 1, 1);
  DwiVolume dwi = test::synthetic_dwi(g, random_tensors(1, 1));
  DwiVolume bad = dwi;
  bad.bvals.pop_back();
  TensorFitResult r = fit_tensors(bad);
  EXPECT_EQ(r.status.code, StatusCode::invalid_input);
  EXPECT_NE(r.status.message.find("bvals: 30 values for 31 volumes"), std::string::npos) << r.status.message;
  bad = dwi;
  bad.bvecs.push_back(Eigen::Vector3d::UnitX());
  r = fit_tensors(bad);
  EXPECT_EQ(r.status.code, StatusCode::invalid_input);
  EXPECT_NE(r.status.message.find("bvecs: 32 vectors"), std::string::npos) << r.status.message;
  bad = dwi;
  for (auto& v : bad.bvecs) v = Eigen::Vector3d::UnitZ();
  r = fit_tensors(bad);
  EXPECT_EQ(r.status.code, StatusCode::invalid_input);
  EXPECT_NE(r.status.message.find("rank"), std::string::npos) << r.status.message;
  TensorFitParams p;
  p.mask.assign(3, 1);
  EXPECT_EQ(fit_tensors(dwi, p).status.code, StatusCode::invalid_input);
}

TEST(TensorFit, ThreadCountDoesNotChangeTheFit) {
  const VolumeGrid g = grid(16, 16, 4);
  const DwiVolume dwi = test::synthetic_dwi(g, random_tensors(g.voxel_count(), 5));
  TensorFitParams one, four;
  one.threads = 1;
  four.threads = 4;
  const auto a = fit_tensors(dwi, one), b = fit_tensors(dwi, four);
  for (std::size_t v = 0; v < g.voxel_count(); ++v) EXPECT_EQ(a.volume.tensors[v].matrix(), b.volume.tensors[v].matrix());
}

}  // namespace
}  // namespace tessera::dti
