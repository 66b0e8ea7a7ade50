// TrackVis .trk against nibabel (reference coordinates in data/eudx_small_25_world.txt, made by
// data/make_trk_reference.py), .trk and TRX round trips, TRX checked by an independent zipfile +
// numpy reader (tests/scripts/check_trx.py), damaged track files refused with the file's name.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "dti_io_test_support.hpp"
#include "run_command.hpp"
#include "tessera/io/dti/trk.hpp"
#include "tessera/io/dti/trx.hpp"

namespace tessera::test::dti_io {
namespace {

namespace io = tessera::io::dti;
using tessera::dti::Tracks;

const std::filesystem::path kTrk = dti_data("dipy_small_25/EuDX_small_25.trk");

Tracks reference_tracks() {
  std::ifstream in(source_dir("tests/unit/dti_io/data/eudx_small_25_world.txt"));
  std::string line, word;
  Tracks t;
  std::vector<Eigen::Vector3f> cur;
  std::size_t count = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("streamlines", 0) == 0) continue;
    if (line[0] == 'n') {
      if (count) t.add(cur);
      cur.clear();
      count = std::stoul(line.substr(2));
      continue;
    }
    std::istringstream s(line);
    Eigen::Vector3f p;
    s >> p.x() >> p.y() >> p.z();
    cur.push_back(p);
  }
  if (count) t.add(cur);
  return t;
}

double max_point_diff(const Tracks& a, const Tracks& b) {
  double worst = 0;
  for (std::size_t i = 0; i < a.points.size() && i < b.points.size(); ++i)
    worst = std::max(worst, double((a.points[i] - b.points[i]).cwiseAbs().maxCoeff()));
  return worst;
}

TEST(DtiTrk, MatchesNibabel) {
  const Tracks t = io::read_trk(kTrk);
  const Tracks ref = reference_tracks();
  ASSERT_EQ(t.track_count(), 60u);
  ASSERT_EQ(ref.track_count(), 60u);
  EXPECT_EQ(t.offsets, ref.offsets);
  EXPECT_EQ(t.points.size(), 228u);
  EXPECT_LT(max_point_diff(t, ref), 1e-5);  // 0 here: same float32 results as nibabel's
  std::printf("  .trk vs nibabel: %zu points, largest coordinate difference %.3g mm\n", t.points.size(), max_point_diff(t, ref));
  EXPECT_EQ(t.grid.dims, (std::array<int, 3>{1, 1, 1}));
}

// The same check against a live nibabel when one is installed (the fixture could go stale).
TEST(DtiTrk, MatchesLiveNibabel) {
  if (run_command("/usr/bin/python3 -c 'import nibabel'").rc != 0) GTEST_SKIP() << "nibabel not installed";
  const auto out = case_dir("dti_io") / "live.txt";
  const auto r = run_command("/usr/bin/python3 " + shell_quoted(source_dir("tests/unit/dti_io/data/make_trk_reference.py").string()) +
                             " " + shell_quoted(kTrk.string()) + " > " + shell_quoted(out.string()));
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(slurp(out), slurp(source_dir("tests/unit/dti_io/data/eudx_small_25_world.txt")));
}

Tracks oblique_tracks() {
  Tracks t;
  t.grid.dims = {20, 30, 40};
  t.grid.voxel_to_world << 0, -2, 0, 20, -1.939744, 0, -0.48723051, 25.1705437, -0.487230003, 0, 1.93974388, 12.3204947, 0, 0, 0, 1;
  for (int k = 0; k < 25; ++k) {
    std::vector<Eigen::Vector3f> tr;
    for (int i = 0; i < 3 + k % 7; ++i) tr.emplace_back(float(k) - 0.25f * float(i), 1.5f * float(i), -3.0f + 0.1f * float(k * i));
    t.add(tr);
  }
  return t;
}

TEST(DtiTrk, RoundTrip) {
  for (const Tracks& a : {io::read_trk(kTrk), oblique_tracks()}) {
    const auto out = case_dir("dti_io") / "rt.trk";
    io::write_trk(out, a);
    const Tracks b = io::read_trk(out);
    EXPECT_EQ(b.offsets, a.offsets);
    EXPECT_LT(max_point_diff(a, b), 1e-4);
    EXPECT_LT((b.grid.voxel_to_world - a.grid.voxel_to_world).cwiseAbs().maxCoeff(), 1e-5);
  }
}

// Our writer with an oblique grid (the shared small_64D affine, voxel order PLS) read back by
// The largest coordinate difference (mm) between `expected` and nibabel's reading of `trk`
// (written to `ref` by make_trk_reference.py); infinity when the point counts differ.
double nibabel_difference(const std::filesystem::path& trk, const Tracks& expected, const std::filesystem::path& ref) {
  const auto r = run_command("/usr/bin/python3 " + shell_quoted(source_dir("tests/unit/dti_io/data/make_trk_reference.py").string()) +
                             " " + shell_quoted(trk.string()) + " > " + shell_quoted(ref.string()));
  EXPECT_EQ(r.rc, 0) << r.err;
  std::ifstream in(ref);
  std::string line;
  std::size_t i = 0;
  double worst = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line[0] == 'n' || line[0] == 's') continue;
    std::istringstream ls(line);
    Eigen::Vector3f p;
    ls >> p.x() >> p.y() >> p.z();
    if (i >= expected.points.size()) return INFINITY;
    worst = std::max(worst, double((p - expected.points[i++]).cwiseAbs().maxCoeff()));
  }
  return i == expected.points.size() ? worst : INFINITY;
}

// nibabel: the same world points.
TEST(DtiTrk, NibabelReadsOurObliqueFile) {
  if (run_command("/usr/bin/python3 -c 'import nibabel'").rc != 0) GTEST_SKIP() << "nibabel not installed";
  const auto dir = case_dir("dti_io");
  const Tracks a = oblique_tracks();
  io::write_trk(dir / "oblique.trk", a);
  const double worst = nibabel_difference(dir / "oblique.trk", a, dir / "oblique_nibabel.txt");
  EXPECT_LT(worst, 1e-5);
  std::printf("  our oblique .trk read by nibabel: %zu points, largest difference %.3g mm\n", a.points.size(), worst);
}

TEST(DtiTrk, FlippedVoxelOrderIsApplied) {
  // vox_to_ras identity but voxel_order "LAS": nibabel flips x about the grid, x' = (dim-1) - x.
  std::string bytes = slurp(kTrk);
  const auto dir = case_dir("dti_io");
  std::int16_t dim = 11;
  std::memcpy(&bytes[6], &dim, 2);
  bytes[948] = 'L';
  spit(dir / "las.trk", bytes);
  const Tracks a = io::read_trk(kTrk), b = io::read_trk(dir / "las.trk");
  ASSERT_EQ(a.points.size(), b.points.size());
  // world = voxmm - 0.5 in the original; flipped: 10 - (voxmm - 0.5).
  EXPECT_NEAR(b.points[0].x(), 10.0f - a.points[0].x(), 1e-4);
  EXPECT_NEAR(b.points[0].y(), a.points[0].y(), 1e-6);
  // And every point as nibabel reads the flipped file, when it is installed.
  if (run_command("/usr/bin/python3 -c 'import nibabel'").rc != 0) return;
  EXPECT_LT(nibabel_difference(dir / "las.trk", b, dir / "las_nibabel.txt"), 1e-5);
}

TEST(DtiTrk, DamagedFilesAreRefused) {
  const std::string good = slurp(kTrk);
  const auto dir = case_dir("dti_io");
  auto with = [&](const char* name, std::string bytes) {
    spit(dir / name, bytes);
    return dir / name;
  };
  auto put32 = [](std::string s, std::size_t off, std::int32_t v) { std::memcpy(&s[off], &v, 4); return s; };
  auto f = with("short.trk", good.substr(0, 500));
  expect_error([&] { io::read_trk(f); }, f, "too short");
  f = with("cut.trk", good.substr(0, good.size() - 6));
  expect_error([&] { io::read_trk(f); }, f);
  f = with("magic.trk", "XRACK" + good.substr(5));
  expect_error([&] { io::read_trk(f); }, f, "TRACK");
  f = with("hdr.trk", put32(good, 996, 999));
  expect_error([&] { io::read_trk(f); }, f, "hdr_size");
  f = with("huge.trk", put32(good, 1000, 0x7fffffff));  // first track claims 2^31 points
  expect_error([&] { io::read_trk(f); }, f, "more than the rest of the file");
  f = with("neg.trk", put32(good, 1000, -5));
  expect_error([&] { io::read_trk(f); }, f, "negative point count");
  f = with("count.trk", put32(good, 988, 59));
  expect_error([&] { io::read_trk(f); }, f, "n_count");
  std::string zero = good;
  std::memset(&zero[12], 0, 4);
  f = with("voxsize.trk", zero);
  expect_error([&] { io::read_trk(f); }, f, "voxel_size");
  std::string nanpt = good;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(&nanpt[1004], &nan, 4);
  f = with("nan.trk", nanpt);
  expect_error([&] { io::read_trk(f); }, f, "not finite");
  std::string order = good;
  std::memcpy(&order[948], "QQQ", 3);
  f = with("order.trk", order);
  expect_error([&] { io::read_trk(f); }, f, "voxel_order");
}

void write_expected(const std::filesystem::path& p, const Tracks& t) {
  std::ofstream out(p);
  out << "streamlines " << t.track_count() << " vertices " << t.points.size() << "\n";
  char buf[100];
  for (const auto& q : t.points) {
    std::snprintf(buf, sizeof buf, "%.9g %.9g %.9g\n", q.x(), q.y(), q.z());
    out << buf;
  }
}

TEST(DtiTrx, RoundTripAndIndependentCheck) {
  for (const Tracks& a : {io::read_trk(kTrk), oblique_tracks(), Tracks{}}) {
    const auto dir = case_dir("dti_io");
    const auto out = dir / "rt.trx";
    io::write_trx(out, a);
    const Tracks b = io::read_trx(out);
    EXPECT_EQ(b.offsets, a.offsets);
    EXPECT_EQ(b.points, a.points);
    EXPECT_EQ(b.grid.dims, a.grid.dims);
    EXPECT_LT((b.grid.voxel_to_world - a.grid.voxel_to_world).cwiseAbs().maxCoeff(), 1e-12);
    if (run_command("/usr/bin/python3 -c 'import numpy'").rc != 0) continue;
    write_expected(dir / "expected.txt", a);
    const auto r = run_command("/usr/bin/python3 " + shell_quoted(source_dir("tests/scripts/check_trx.py").string()) + " " +
                               shell_quoted(out.string()) + " " + shell_quoted((dir / "expected.txt").string()));
    EXPECT_EQ(r.rc, 0) << r.out << r.err;
    EXPECT_EQ(r.out, "ok\n");
    std::size_t entries = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++entries;
    EXPECT_EQ(entries, 2u) << "only rt.trx and expected.txt: no staging left behind";
  }
}

TEST(DtiTrx, WriterStreamsAndAbandonsCleanly) {
  const auto dir = case_dir("dti_io");
  const auto out = dir / "stream.trx";
  spit(out, "original");
  {
    io::TrxWriter w(out, {});
    w.add({Eigen::Vector3f(1, 2, 3)});
    EXPECT_EQ(w.track_count(), 1u);
  }  // destroyed without close(): original kept, nothing left behind
  EXPECT_EQ(slurp(out), "original");
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1u);
  io::TrxWriter w(out, {});
  for (int t = 0; t < 1000; ++t) w.add(std::vector<Eigen::Vector3f>(std::size_t(t % 5 + 1), Eigen::Vector3f(float(t), 0, 1)));
  w.close();
  const Tracks r = io::read_trx(out);
  EXPECT_EQ(r.track_count(), 1000u);
  EXPECT_EQ(r.points.size(), 3000u);
  EXPECT_EQ(r.points[r.offsets[999]].x(), 999.0f);
}

TEST(DtiTrx, DamagedArchivesAreRefused) {
  const auto dir = case_dir("dti_io");
  const auto good = dir / "good.trx";
  io::write_trx(good, oblique_tracks());
  const std::string bytes = slurp(good);
  auto f = dir / "cut.trx";
  spit(f, bytes.substr(0, bytes.size() / 2));
  expect_error([&] { io::read_trx(f); }, f);
  f = dir / "text.trx";
  spit(f, "not a zip");
  expect_error([&] { io::read_trx(f); }, f, "zip");
  // NB_VERTICES inflated in header.json (stored entry, so patch the text in place, same length).
  std::string big = bytes;
  const std::string key = "\"NB_VERTICES\": ";
  const std::size_t at = big.find(key);
  ASSERT_NE(at, std::string::npos);
  big.replace(at + key.size(), 3, "999");
  f = dir / "count.trx";
  spit(f, big);
  expect_error([&] { io::read_trx(f); }, f);
}

}  // namespace
}  // namespace tessera::test::dti_io
