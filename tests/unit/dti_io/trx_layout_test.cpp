// TRX archives laid out by hand (libzip here, as another writer would): float16 / float64
// positions, uint32 offsets, deflated entries, dps/ and dpv/ folders; and archives whose header
// or offsets contradict the data, refused before allocating.
#include <gtest/gtest.h>

#include <zip.h>

#include <cstring>
#include <utility>

#include "dti_io_test_support.hpp"
#include "tessera/io/dti/trx.hpp"

namespace tessera::test::dti_io {
namespace {

namespace io = tessera::io::dti;

struct Entry {
  std::string name, bytes;
  bool deflate = false;
};

void make_zip(const std::filesystem::path& path, const std::vector<Entry>& entries) {
  std::filesystem::remove(path);
  int err = 0;
  zip_t* z = zip_open(path.c_str(), ZIP_CREATE | ZIP_EXCL, &err);
  ASSERT_NE(z, nullptr);
  for (const Entry& e : entries) {
    zip_source_t* s = zip_source_buffer(z, e.bytes.data(), e.bytes.size(), 0);
    const zip_int64_t i = zip_file_add(z, e.name.c_str(), s, 0);
    ASSERT_GE(i, 0);
    zip_set_file_compression(z, zip_uint64_t(i), e.deflate ? ZIP_CM_DEFLATE : ZIP_CM_STORE, 0);
  }
  ASSERT_EQ(zip_close(z), 0);
}

template <class T>
std::string bytes_of(const std::vector<T>& v) {
  return std::string(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
}

std::string header(int ns, int nv) {
  char buf[300];
  std::snprintf(buf, sizeof buf,
                "{\"DIMENSIONS\": [10, 20, 30], \"VOXEL_TO_RASMM\": [[2,0,0,-10],[0,2,0,-20],[0,0,2,-30],[0,0,0,1]],"
                " \"NB_STREAMLINES\": %d, \"NB_VERTICES\": %d}",
                ns, nv);
  return buf;
}

// Three tracks of 2, 1 and 3 points; coordinates exact in float16 (multiples of 1/4 below 512).
const std::vector<float> kPoints = {0, 0, 0, 1, 2, 3, 4.5f, -5, 6.25f, 7, 8, 9, -10, 11, 12, 13.75f, 14, 15};
const std::vector<std::uint64_t> kOffsets = {0, 2, 3};

std::uint16_t to_half(float f) {  // exact for the values above
  if (f == 0) return 0;
  std::uint32_t x;
  std::memcpy(&x, &f, 4);
  const std::uint32_t sign = (x >> 16) & 0x8000u;
  const int exp = int((x >> 23) & 0xff) - 127 + 15;
  return std::uint16_t(sign | std::uint32_t(exp) << 10 | ((x >> 13) & 0x3ffu));
}

void expect_tracks(const tessera::dti::Tracks& t) {
  ASSERT_EQ(t.track_count(), 3u);
  EXPECT_EQ(t.offsets, (std::vector<std::uint64_t>{0, 2, 3, 6}));
  for (std::size_t i = 0; i < 6; ++i)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(t.points[i][c], kPoints[3 * i + std::size_t(c)]) << i;
  EXPECT_EQ(t.grid.dims, (std::array<int, 3>{10, 20, 30}));
  EXPECT_EQ(t.grid.voxel_to_world(1, 3), -20.0);
}

TEST(DtiTrxLayout, Float16Uint32DeflatedWithDataFolders) {
  std::vector<std::uint16_t> half;
  for (float f : kPoints) half.push_back(to_half(f));
  const std::vector<std::uint32_t> off32(kOffsets.begin(), kOffsets.end());
  const auto f = case_dir("dti_io") / "f16.trx";
  make_zip(f, {{"header.json", header(3, 6), true},
               {"positions.3.float16", bytes_of(half), true},
               {"offsets.uint32", bytes_of(off32)},
               {"dps/weight.float32", bytes_of(std::vector<float>{1, 2, 3})},
               {"dpv/fa.float32", bytes_of(std::vector<float>(6, 0.5f))}});
  expect_tracks(io::read_trx(f));
}

TEST(DtiTrxLayout, Float64Uint64) {
  const std::vector<double> d(kPoints.begin(), kPoints.end());
  const auto f = case_dir("dti_io") / "f64.trx";
  make_zip(f, {{"header.json", header(3, 6)}, {"positions.3.float64", bytes_of(d)}, {"offsets.uint64", bytes_of(kOffsets)}});
  expect_tracks(io::read_trx(f));
}

TEST(DtiTrxLayout, ContradictionsAreRefused) {
  const auto dir = case_dir("dti_io");
  const std::string pos = bytes_of(kPoints), off = bytes_of(kOffsets);
  auto refuse = [&](const char* name, std::vector<Entry> entries, const std::string& fragment) {
    const auto f = dir / name;
    make_zip(f, entries);
    expect_error([&] { io::read_trx(f); }, f, fragment);
  };
  refuse("nohdr.trx", {{"positions.3.float32", pos}, {"offsets.uint64", off}}, "header.json");
  refuse("json.trx", {{"header.json", "{nope"}, {"positions.3.float32", pos}, {"offsets.uint64", off}}, "not a JSON object");
  refuse("key.trx", {{"header.json", "{\"NB_VERTICES\": 6}"}, {"positions.3.float32", pos}, {"offsets.uint64", off}},
         "NB_STREAMLINES");
  refuse("type.trx", {{"header.json", header(3, 6)}, {"positions.3.int8", pos}, {"offsets.uint64", off}}, "float16");
  refuse("count.trx", {{"header.json", header(3, 7)}, {"positions.3.float32", pos}, {"offsets.uint64", off}}, "does not match");
  // 2^40 vertices claimed: refused by the size check against the limit, nothing allocated.
  refuse("huge.trx", {{"header.json", header(3, 0) .replace(header(3, 0).find("\"NB_VERTICES\": 0"), 16, "\"NB_VERTICES\": 1099511627776")},
                      {"positions.3.float32", pos}, {"offsets.uint64", off}},
         "needs more than");
  refuse("order.trx", {{"header.json", header(3, 6)}, {"positions.3.float32", pos},
                       {"offsets.uint64", bytes_of(std::vector<std::uint64_t>{0, 4, 3})}},
         "never decrease");
  std::vector<float> nan = kPoints;
  nan[4] = std::numeric_limits<float>::quiet_NaN();
  refuse("nan.trx", {{"header.json", header(3, 6)}, {"positions.3.float32", bytes_of(nan)}, {"offsets.uint64", off}}, "not finite");
  refuse("affine.trx",
         {{"header.json", "{\"NB_STREAMLINES\": 3, \"NB_VERTICES\": 6, \"VOXEL_TO_RASMM\": [[1,0],[0,1]]}"},
          {"positions.3.float32", pos}, {"offsets.uint64", off}},
         "4x4");
}

}  // namespace
}  // namespace tessera::test::dti_io
