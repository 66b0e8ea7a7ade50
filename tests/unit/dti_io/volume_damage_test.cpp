// Damaged tensor and scalar volumes: truncated data, absurd dimensions (refused before anything
// is allocated), header fields that cannot be interpreted, NaN / zero / indefinite tensors masked
// and counted. Every refusal is a tessera::Error naming the file.
#include <gtest/gtest.h>

#include <zlib.h>

#include <cstring>
#include <sys/stat.h>
#include <limits>

#include "dti_io_test_support.hpp"
#include "tessera/io/dti/dti_formats.hpp"
#include "tessera/io/dti/scalar_reader.hpp"
#include "tessera/io/dti/tensor_reader.hpp"

namespace tessera::test::dti_io {
namespace {

namespace io = tessera::io::dti;

std::string nrrd_header(const std::string& fields, const std::string& raw) {
  std::string h = "NRRD0005\ntype: float\ndimension: 4\n";
  h.append(fields);
  h.append("endian: little\nencoding: raw\ndata file: ");
  h.append(raw);
  h.append("\n");
  return h;
}

const std::string kRas = "space: right-anterior-superior\n";
const std::string kDirs = "space directions: none (2,0,0) (0,2,0) (0,0,2)\n";
const std::string kKinds = "kinds: 3D-masked-symmetric-matrix space space space\n";

TEST(DtiVolumeDamage, NiftiTruncatedAndAbsurdDims) {
  const auto dir = case_dir("dti_io");
  const std::string good = slurp(tensor_nifti());
  auto f = dir / "cut.nii";
  spit(f, good.substr(0, good.size() / 2));
  expect_error([&] { io::read_tensor_volume(f); }, f, "truncated");
  f = dir / "header_only.nii";
  spit(f, good.substr(0, 200));
  expect_error([&] { io::read_tensor_volume(f); }, f, "too short");
  std::string huge = good;
  const std::int16_t big = 30000;
  for (int d = 1; d <= 3; ++d) std::memcpy(&huge[40 + 2 * d], &big, 2);  // dim[1..3]: 30000^3 x 6 floats = 648 TB
  f = dir / "huge.nii";
  spit(f, huge);
  expect_error([&] { io::read_tensor_volume(f); }, f, "needs more than");
  // The same header compressed: the size cannot be checked against the file, the deflate bound can.
  f = dir / "huge.nii.gz";
  gzFile gz = gzopen(f.c_str(), "wb");
  gzwrite(gz, huge.data(), unsigned(huge.size()));
  gzclose(gz);
  expect_error([&] { io::read_tensor_volume(f); }, f, "needs more than");
  // Under the volume limit (500^3 x 6 floats = 3 GB) but far more than a few kB of deflate can expand to.
  std::string mid = good;
  const std::int16_t d500 = 500;
  for (int d = 1; d <= 3; ++d) std::memcpy(&mid[40 + 2 * d], &d500, 2);
  f = dir / "mid.nii.gz";
  gz = gzopen(f.c_str(), "wb");
  gzwrite(gz, mid.data(), unsigned(mid.size()));
  gzclose(gz);
  expect_error([&] { io::read_tensor_volume(f); }, f, "more data than this compressed file can hold");
  // A .nii.gz cut in the middle of its deflate stream.
  f = dir / "whole.nii.gz";
  gz = gzopen(f.c_str(), "wb");
  gzwrite(gz, good.data(), unsigned(good.size()));
  gzclose(gz);
  const std::string packed = slurp(f);
  f = dir / "cut.nii.gz";
  spit(f, packed.substr(0, packed.size() / 2));
  expect_error([&] { io::read_tensor_volume(f); }, f, "cannot read the image data");
  f = dir / "garbage.nii";
  spit(f, std::string(400, 'x'));
  expect_error([&] { io::read_tensor_volume(f); }, f, "NIfTI");
  expect_error([&] { io::read_tensor_volume(fa_nifti()); }, fa_nifti(), "5D");  // a scalar map is not a tensor image
  expect_error([&] { io::read_scalar_volume(tensor_nifti()); }, tensor_nifti(), "3D scalar");
}

TEST(DtiVolumeDamage, NrrdHeadersThatCannotBeInterpreted) {
  const auto dir = case_dir("dti_io");
  const std::string raw = dti_data("small_64D_tensor/small_64D_dti.raw").string();
  auto check = [&](const char* name, const std::string& header, const std::string& fragment) {
    const auto f = dir / name;
    spit(f, header);
    expect_error([&] { io::read_tensor_volume(f); }, f, fragment);
  };
  check("huge.nhdr", nrrd_header("sizes: 7 100000 100000 100000\n" + kRas + kDirs + kKinds, raw), "needs more than");
  check("kind.nhdr", nrrd_header("sizes: 7 10 10 10\n" + kRas + kDirs + "kinds: vector space space space\n", raw),
        "3D-symmetric-matrix");
  check("middle.nhdr",
        nrrd_header("sizes: 10 7 10 10\n" + kRas + "space directions: (2,0,0) none (0,2,0) (0,0,2)\n" +
                        "kinds: space 3D-masked-symmetric-matrix space space\n", raw),
        "must be the first or the last axis");
  check("count.nhdr", nrrd_header("sizes: 6 10 10 10\n" + kRas + kDirs + kKinds, raw), "requires size 7, but have 6");
  check("space.nhdr", nrrd_header("sizes: 7 10 10 10\nspace dimension: 3\n" + kDirs + kKinds, raw), "right-anterior-superior");
  check("handed.nhdr", nrrd_header("sizes: 7 10 10 10\nspace: 3D-right-handed\n" + kDirs + kKinds, raw), "cannot place it in RAS");
  check("scanner.nhdr", nrrd_header("sizes: 7 10 10 10\nspace: scanner-xyz\n" + kDirs + kKinds, raw), "cannot place it in RAS");
  check("nodirs.nhdr", nrrd_header("sizes: 7 10 10 10\n" + kKinds, raw), "space");
  check("singular.nhdr", nrrd_header("sizes: 7 10 10 10\n" + kRas + "space directions: none (2,0,0) (2,0,0) (0,0,2)\n" + kKinds, raw),
        "singular");
  check("text.nhdr", nrrd_header("sizes: 7 10 ten 10\n" + kRas + kDirs + kKinds, raw), "NRRD");
  check("missing.nhdr", nrrd_header("sizes: 7 10 10 10\n" + kRas + kDirs + kKinds, (dir / "nothere.raw").string()), "");
  std::filesystem::remove(dir / "fifo.raw");  // left by an earlier run
  ASSERT_EQ(::mkfifo((dir / "fifo.raw").c_str(), 0600), 0);
  check("fifo.nhdr", nrrd_header("sizes: 7 10 10 10\n" + kRas + kDirs + kKinds, "fifo.raw"), "FIFO");
  check("numbered.nhdr", nrrd_header("sizes: 7 10 10 10\n" + kRas + kDirs + kKinds, "part%03d.raw 1 10 1 2"), "numbered");
  spit(dir / "short.raw", slurp(raw).substr(0, 1000));
  check("shortraw.nhdr", nrrd_header("sizes: 7 10 10 10\n" + kRas + kDirs + kKinds, "short.raw"), "cannot read the data");
  check("notnrrd.nrrd", "hello\n", "NRRD");
}

TEST(DtiVolumeDamage, BadTensorsAreMaskedAndCounted) {
  tessera::dti::TensorVolume v;
  v.grid.dims = {2, 2, 2};
  v.grid.voxel_to_world.topLeftCorner<3, 3>() *= 2.0;
  v.tensors.assign(8, tessera::dti::Tensor6{1.7e-3f, 1e-4f, 0, 3e-4f, 0, 3e-4f});
  v.mask.assign(8, 1);
  v.tensors[1].xy = std::numeric_limits<float>::quiet_NaN();
  v.tensors[2] = {};                                      // zero
  v.tensors[3] = {1e-3f, 0, 0, -5e-4f, 0, 2e-4f};          // indefinite
  v.tensors[4].zz = std::numeric_limits<float>::infinity();
  for (const char* ext : {".nii", ".nrrd"}) {
    const auto f = case_dir("dti_io") / (std::string("bad") + ext);
    io::write_tensor_volume(f, v);
    const auto r = io::read_tensor_volume(f);
    EXPECT_EQ(r.rejected_voxels, ext == std::string(".nii") ? 4u : 4u) << ext;
    for (int i = 0; i < 8; ++i) {
      EXPECT_EQ(r.mask[std::size_t(i)], i >= 1 && i <= 4 ? 0 : 1) << ext << " voxel " << i;
      EXPECT_TRUE(r.tensors[std::size_t(i)].finite());
    }
  }
}

TEST(DtiFormats, SniffsTensorAndTrackFiles) {
  EXPECT_TRUE(io::is_tensor_file(tensor_nrrd()));
  EXPECT_TRUE(io::is_tensor_file(tensor_nifti()));
  EXPECT_FALSE(io::is_tensor_file(fa_nifti()));
  EXPECT_FALSE(io::is_tensor_file(dti_data("dipy_small_64D/small_64D.nii")));
  EXPECT_FALSE(io::is_tensor_file(dti_data("nothere.nii")));
  EXPECT_FALSE(io::is_tensor_file(dti_data("dipy_small_25/EuDX_small_25.trk")));
  EXPECT_TRUE(io::is_track_file(dti_data("dipy_small_25/EuDX_small_25.trk")));
  EXPECT_TRUE(io::is_track_file("x.TRX"));
  EXPECT_FALSE(io::is_track_file(tensor_nrrd()));
  EXPECT_TRUE(io::is_dti_file(tensor_nrrd()));
  EXPECT_TRUE(io::is_dti_file("tracks.trk"));
  EXPECT_FALSE(io::is_dti_file(fa_nifti()));
}

}  // namespace
}  // namespace tessera::test::dti_io
