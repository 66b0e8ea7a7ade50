// The shared tensor files (one WLS fit of dipy's small_64D written as NRRD in the world frame and
// as NIfTI in the voxel frame) read to the same grid and the same world tensors; FA from them
// matches the shared FA map; NRRD and NIfTI round trips; LPS, measurement frames and a tensor
// axis given last are converted.
#include <gtest/gtest.h>

#include <zlib.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "dti_io_test_support.hpp"
#include "run_command.hpp"
#include "tessera/dti/tensor_math.hpp"
#include "tessera/io/dti/scalar_reader.hpp"
#include "tessera/io/dti/tensor_reader.hpp"

namespace tessera::test::dti_io {
namespace {

using tessera::dti::Tensor6;
using tessera::dti::TensorVolume;
namespace io = tessera::io::dti;

double max_abs(const Tensor6& t) { return t.matrix().cwiseAbs().maxCoeff(); }
double diff(const Tensor6& a, const Tensor6& b) { return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff(); }

TEST(DtiTensorRead, NrrdGridAndMask) {
  const TensorVolume v = io::read_tensor_volume(tensor_nrrd());
  EXPECT_EQ(v.grid.dims, (std::array<int, 3>{10, 10, 10}));
  Eigen::Matrix4d expected;
  expected << 0, -2, 0, 20, -1.939744, 0, -0.48723051, 25.1705437, -0.487230003, 0, 1.93974388, 12.3204947, 0, 0, 0, 1;
  EXPECT_LT((v.grid.voxel_to_world - expected).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_EQ(v.tensors.size(), 1000u);
  std::size_t inside = 0;
  for (auto m : v.mask) inside += m;
  // The file's mask holds 996 voxels (README); 28 of their WLS tensors have a non-positive
  // eigenvalue (numpy's eigvalsh agrees) and are masked out and counted.
  EXPECT_EQ(inside, 968u);
  EXPECT_EQ(v.rejected_voxels, 28u);
  EXPECT_LE(inside, 1000u);
  std::printf("  NRRD: %zu voxels in the mask, %zu rejected by the reader\n", inside, v.rejected_voxels);
}

TEST(DtiTensorRead, NrrdAndNiftiGiveTheSameWorldPositionsAndTensors) {
  const TensorVolume a = io::read_tensor_volume(tensor_nrrd());
  const TensorVolume b = io::read_tensor_volume(tensor_nifti());
  ASSERT_EQ(a.grid.dims, b.grid.dims);
  for (int k = 0; k < 10; k += 3)
    for (int j = 0; j < 10; j += 3)
      for (int i = 0; i < 10; i += 3)
        EXPECT_LT((a.grid.to_world({double(i), double(j), double(k)}) - b.grid.to_world({double(i), double(j), double(k)})).norm(), 1e-4);
  std::size_t compared = 0, mask_differs = 0;
  double worst = 0;
  for (std::size_t v = 0; v < a.tensors.size(); ++v) {
    if (a.mask[v] != b.mask[v]) ++mask_differs;
    if (!a.mask[v] || !b.mask[v]) continue;
    worst = std::max(worst, diff(a.tensors[v], b.tensors[v]) / max_abs(a.tensors[v]));
    ++compared;
  }
  EXPECT_GT(compared, 900u);
  EXPECT_EQ(mask_differs, 0u);
  // NIfTI has no mask: the 4 zero voxels outside the fit count as rejected too, with the 28
  // non-positive-definite ones.
  EXPECT_EQ(b.rejected_voxels, 32u);
  EXPECT_LT(worst, 1e-5) << "largest relative difference over " << compared << " voxels";
  std::printf("  NRRD vs NIfTI: %zu voxels in both masks, largest relative difference %.3g\n", compared, worst);
}

TEST(DtiTensorRead, FaFromTheTensorsMatchesTheSharedFaMap) {
  const TensorVolume t = io::read_tensor_volume(tensor_nrrd());
  const tessera::dti::ScalarVolume fa = io::read_scalar_volume(fa_nifti());
  ASSERT_EQ(fa.grid.dims, t.grid.dims);
  EXPECT_LT((fa.grid.voxel_to_world - t.grid.voxel_to_world).cwiseAbs().maxCoeff(), 1e-5);
  double worst = 0;
  std::size_t n = 0;
  for (std::size_t v = 0; v < t.tensors.size(); ++v) {
    if (!t.mask[v]) continue;
    const double f = tessera::dti::fractional_anisotropy(tessera::dti::eigensystem(t.tensors[v]).values);
    worst = std::max(worst, std::abs(f - fa.values[v]));
    ++n;
  }
  EXPECT_GT(n, 900u);
  EXPECT_LT(worst, 1e-4);
  std::printf("  FA from the NRRD tensors vs small_64D_fa.nii: %zu voxels, largest difference %.3g\n", n, worst);
}

class DtiTensorRoundTrip : public ::testing::TestWithParam<const char*> {};

TEST_P(DtiTensorRoundTrip, WriteThenReadGivesTheSameVolume) {
  const TensorVolume a = io::read_tensor_volume(tensor_nrrd());
  const auto out = case_dir("dti_io") / (std::string("tensors") + GetParam());
  io::write_tensor_volume(out, a);
  const TensorVolume b = io::read_tensor_volume(out);
  ASSERT_EQ(b.grid.dims, a.grid.dims);
  EXPECT_LT((a.grid.voxel_to_world - b.grid.voxel_to_world).cwiseAbs().maxCoeff(), 1e-5);
  EXPECT_EQ(a.mask, b.mask);
  double worst = 0;
  for (std::size_t v = 0; v < a.tensors.size(); ++v)
    if (a.mask[v]) worst = std::max(worst, diff(a.tensors[v], b.tensors[v]) / max_abs(a.tensors[v]));
  EXPECT_LT(worst, 1e-5);
}

INSTANTIATE_TEST_SUITE_P(Formats, DtiTensorRoundTrip, ::testing::Values(".nrrd", ".nhdr", ".nii", ".nii.gz"));

// The NRRD's world-frame tensors written as NIfTI (rotated back into the voxel frame) and read by
// nibabel equal the shared NIfTI of the same fit: the lower-triangular order and the frame match
// what dipy wrote, not only what our own reader expects.
TEST(DtiTensorRead, NibabelReadsOurNiftiAsTheSharedOne) {
  if (run_command("/usr/bin/python3 -c 'import nibabel'").rc != 0) GTEST_SKIP() << "nibabel not installed";
  const auto out = case_dir("dti_io") / "from_nrrd.nii";
  io::write_tensor_nifti(out, io::read_tensor_volume(tensor_nrrd()));
  const std::string py =
      "import sys, nibabel as nib, numpy as np\n"
      "a = nib.load(sys.argv[1]); b = nib.load(sys.argv[2])\n"
      "A = a.get_fdata(); B = b.get_fdata(); m = np.abs(B).max(axis=(3, 4)) > 0\n"
      "print(b.shape == a.shape, int(b.header['intent_code']), np.abs(a.affine - b.affine).max(), int(m.sum()),"
      " np.abs(A - B)[m].max() / np.abs(A).max())\n";
  const auto script = case_dir("dti_io") / "compare.py";
  spit(script, py);
  const auto r = run_command("/usr/bin/python3 " + shell_quoted(script.string()) + " " + shell_quoted(tensor_nifti().string()) + " " +
                             shell_quoted(out.string()));
  ASSERT_EQ(r.rc, 0) << r.err;
  std::istringstream in(r.out);
  std::string same_shape;
  int intent = 0, voxels = 0;
  double affine_diff = 1, rel = 1;
  in >> same_shape >> intent >> affine_diff >> voxels >> rel;
  EXPECT_EQ(same_shape, "True");
  EXPECT_EQ(intent, 1005);
  EXPECT_LT(affine_diff, 1e-6);
  EXPECT_EQ(voxels, 968);
  EXPECT_LT(rel, 1e-5) << r.out;
  std::printf("  our NIfTI vs the shared one, read by nibabel: %d voxels, largest relative difference %.3g\n", voxels, rel);
}

TEST(DtiTensorRead, WritingKeepsTheOriginalWhenItFails) {
  const TensorVolume a = io::read_tensor_volume(tensor_nrrd());
  const auto dir = case_dir("dti_io");
  const auto out = dir / "keep.nrrd";
  spit(out, "original");
  TensorVolume broken = a;
  broken.tensors.pop_back();
  EXPECT_THROW(io::write_tensor_nrrd(out, broken), tessera::Error);
  EXPECT_EQ(slurp(out), "original");
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1u) << "no staging folder left behind";
}

// A one-voxel-per-axis synthetic NRRD in LPS with a rotated measurement frame and the tensor axis
// last: the reader must give D_world = F M D M^T F with F = diag(-1, -1, 1).
TEST(DtiTensorRead, LpsMeasurementFrameAndTensorAxisLast) {
  const auto dir = case_dir("dti_io");
  const Eigen::Matrix3d d = (Eigen::Matrix3d() << 3, 0.5, 0.2, 0.5, 2, 0.1, 0.2, 0.1, 1).finished() * 1e-3;
  std::vector<float> data;
  const int n = 2 * 2 * 2;
  const float comps[6] = {float(d(0, 0)), float(d(0, 1)), float(d(0, 2)), float(d(1, 1)), float(d(1, 2)), float(d(2, 2))};
  for (int c = 0; c < 6; ++c)
    for (int v = 0; v < n; ++v) data.push_back(comps[c]);
  spit(dir / "lps.raw", std::string(reinterpret_cast<const char*>(data.data()), data.size() * 4));
  spit(dir / "lps.nhdr",
       "NRRD0004\ntype: float\ndimension: 4\nspace: left-posterior-superior\nsizes: 2 2 2 6\n"
       "space directions: (2,0,0) (0,2,0) (0,0,3) none\nkinds: space space space 3D-symmetric-matrix\n"
       "endian: little\nencoding: raw\nspace origin: (10,20,30)\n"
       "measurement frame: (0,1,0) (-1,0,0) (0,0,1)\ndata file: lps.raw\n");
  const TensorVolume v = io::read_tensor_volume(dir / "lps.nhdr");
  Eigen::Matrix3d m;
  m.col(0) = Eigen::Vector3d(0, 1, 0);
  m.col(1) = Eigen::Vector3d(-1, 0, 0);
  m.col(2) = Eigen::Vector3d(0, 0, 1);
  const Eigen::Matrix3d f = Eigen::Vector3d(-1, -1, 1).asDiagonal();
  const Eigen::Matrix3d expected = f * m * d * m.transpose() * f;
  EXPECT_LT((v.tensors[5].matrix() - expected).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((v.grid.to_world({1, 1, 1}) - Eigen::Vector3d(-12, -22, 33)).norm(), 1e-9);
  EXPECT_EQ(v.rejected_voxels, 0u);
}

// The shared header with its data gzip-compressed (encoding: gzip, data file: .raw.gz).
TEST(DtiTensorRead, DetachedGzipData) {
  const auto dir = case_dir("dti_io");
  const std::string raw = slurp(dti_data("small_64D_tensor/small_64D_dti.raw"));
  gzFile gz = gzopen((dir / "t.raw.gz").c_str(), "wb");
  gzwrite(gz, raw.data(), unsigned(raw.size()));
  gzclose(gz);
  std::string h = slurp(tensor_nrrd());
  h.replace(h.find("encoding: raw"), 13, "encoding: gzip");
  h.replace(h.find("data file: small_64D_dti.raw"), 28, "data file: t.raw.gz");
  spit(dir / "t.nhdr", h);
  const TensorVolume a = io::read_tensor_volume(tensor_nrrd()), b = io::read_tensor_volume(dir / "t.nhdr");
  EXPECT_EQ(a.mask, b.mask);
  for (std::size_t v = 0; v < a.tensors.size(); ++v) ASSERT_EQ(diff(a.tensors[v], b.tensors[v]), 0.0) << v;
}

TEST(DtiScalarIo, SclSlopeAndInterceptAreApplied) {
  std::string bytes = slurp(fa_nifti());
  const float slope = 2.0f, inter = 0.5f;
  std::memcpy(&bytes[112], &slope, 4);  // scl_slope, scl_inter (nifti1.h)
  std::memcpy(&bytes[116], &inter, 4);
  const auto f = case_dir("dti_io") / "scaled.nii";
  spit(f, bytes);
  const auto a = io::read_scalar_volume(fa_nifti()), b = io::read_scalar_volume(f);
  for (std::size_t v = 0; v < a.values.size(); ++v) ASSERT_FLOAT_EQ(b.values[v], 2.0f * a.values[v] + 0.5f) << v;
}

TEST(DtiScalarIo, RoundTripNiftiAndNrrd) {
  const tessera::dti::ScalarVolume fa = io::read_scalar_volume(fa_nifti());
  for (const char* ext : {".nii.gz", ".nrrd"}) {
    const auto out = case_dir("dti_io") / (std::string("fa") + ext);
    io::write_scalar_volume(out, fa);
    const tessera::dti::ScalarVolume b = io::read_scalar_volume(out);
    EXPECT_EQ(b.values, fa.values) << ext;
    EXPECT_LT((b.grid.voxel_to_world - fa.grid.voxel_to_world).cwiseAbs().maxCoeff(), 1e-5) << ext;
  }
}

}  // namespace
}  // namespace tessera::test::dti_io
