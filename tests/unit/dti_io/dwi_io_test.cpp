// DWI NIfTI + bval + bvec: the shared small_64D (int16, bvec as 65 rows of 3 with a NaN b0) and
// small_25 (uint8 .nii.gz, FSL 3 rows); gradient tables that do not fit are refused with file:line.
#include <gtest/gtest.h>

#include <cctype>

#include "dti_io_test_support.hpp"
#include "tessera/io/dti/dwi_reader.hpp"

namespace tessera::test::dti_io {
namespace {

namespace io = tessera::io::dti;

TEST(DtiDwiRead, Small64D) {
  const auto dwi = io::read_dwi(dti_data("dipy_small_64D/small_64D.nii"), dti_data("dipy_small_64D/small_64D.bval"),
                                dti_data("dipy_small_64D/small_64D.bvec"));
  EXPECT_EQ(dwi.grid.dims, (std::array<int, 3>{10, 10, 10}));
  EXPECT_EQ(dwi.volume_count, 65);
  ASSERT_EQ(dwi.bvals.size(), 65u);
  ASSERT_EQ(dwi.bvecs.size(), 65u);
  EXPECT_EQ(dwi.signal.size(), 65000u);
  EXPECT_EQ(dwi.bvals[0], 0.0);
  EXPECT_EQ(dwi.bvecs[0].norm(), 0.0);  // "nan nan nan" for the b0
  for (int v = 1; v < 65; ++v) {
    EXPECT_NEAR(dwi.bvals[v], 1000, 100) << v;
    EXPECT_NEAR(dwi.bvecs[v].norm(), 1.0, 1e-9) << v;
  }
  EXPECT_NEAR(dwi.bvecs[1].y(), 0.9999827, 1e-6);
  EXPECT_NEAR(dwi.grid.voxel_to_world(0, 3), 20.0, 1e-6);
  // The b0 is brighter than the diffusion weighted volumes of the same voxel, somewhere.
  const std::size_t mid = dwi.grid.index(5, 5, 5);
  EXPECT_GT(dwi.signal[mid * 65 + 0], dwi.signal[mid * 65 + 1]);
}

TEST(DtiDwiRead, Small25FslRowsAndGzip) {
  const auto dwi = io::read_dwi(dti_data("dipy_small_25/small_25.nii.gz"), dti_data("dipy_small_25/small_25.bval"),
                                dti_data("dipy_small_25/small_25.bvec"));
  EXPECT_EQ(dwi.grid.dims, (std::array<int, 3>{10, 8, 2}));
  EXPECT_EQ(dwi.volume_count, 26);
  EXPECT_EQ(dwi.bvals[1], 2000.0);
  EXPECT_NEAR(dwi.bvecs[1].x(), -0.3347, 1e-3);
  EXPECT_NEAR(dwi.grid.voxel_to_world(0, 3), -80.0, 1e-9);  // qform only: the reader falls back to it
}

TEST(DtiDwiRead, MismatchedTablesAreLocated) {
  const auto dir = case_dir("dti_io");
  const auto nii = dti_data("dipy_small_64D/small_64D.nii");
  const auto bvec = dti_data("dipy_small_64D/small_64D.bvec");
  std::string bval = slurp(dti_data("dipy_small_64D/small_64D.bval"));
  while (!bval.empty() && std::isspace(static_cast<unsigned char>(bval.back()))) bval.pop_back();  // the file ends in " "
  spit(dir / "short.bval", bval.substr(0, bval.rfind(' ')));
  expect_error([&] { io::read_dwi(nii, dir / "short.bval", bvec); }, dir / "short.bval", "short.bval:1: the row has 64 values, the image has 65");
  spit(dir / "word.bval", "0 1000 x1000\n");
  expect_error([&] { io::read_dwi(nii, dir / "word.bval", bvec); }, dir / "word.bval", "word.bval:1:8: expected a number");
  std::string v = slurp(bvec);
  spit(dir / "cut.bvec", v.substr(0, v.rfind('\n', v.size() - 2) + 1));
  expect_error([&] { io::read_dwi(nii, dti_data("dipy_small_64D/small_64D.bval"), dir / "cut.bvec"); }, dir / "cut.bvec",
               "rows of 3");
  spit(dir / "nan.bvec", "nan nan nan\n" + v.substr(v.find('\n') + 1, std::string::npos));
  std::string b2 = bval;
  b2[0] = '5';  // b0 becomes b = 5 with a NaN gradient
  spit(dir / "b5.bval", b2);
  expect_error([&] { io::read_dwi(nii, dir / "b5.bval", bvec); }, bvec, "small_64D.bvec:1: gradient 1 is zero or not a number");
}

}  // namespace
}  // namespace tessera::test::dti_io
