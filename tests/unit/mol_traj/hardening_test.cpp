// Damaged trajectories as users meet them (issue classes of docs/reliability.md): concatenated
// DCDs, undecodable XTC frames, non-finite positions, FIFOs; the CLI's error-or-skip policy.
#include <sys/stat.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include "file_text.hpp"
#include <nlohmann/json.hpp>

#include "run_command.hpp"
#include "test_paths.hpp"
#include "tessera/io/traj/frame_check.hpp"
#include "tessera/io/traj/open_trajectory.hpp"
#include "tessera/mol/traj/frame_cache.hpp"

namespace tessera {
namespace {

io::TrajectoryOpenOptions uncached() {
  io::TrajectoryOpenOptions o;
  o.use_index_cache = false;
  return o;
}

using tessera::test::slurp;

std::filesystem::path write_file(const std::string& name, const std::string& bytes) {
  auto p = test::case_dir("mol_traj_hardening") / name;
  std::ofstream(p, std::ios::binary | std::ios::trunc).write(bytes.data(), std::streamsize(bytes.size()));
  return p;
}

std::uint32_t be32(const std::string& s, std::size_t at) {
  return (std::uint32_t(std::uint8_t(s[at])) << 24) | (std::uint32_t(std::uint8_t(s[at + 1])) << 16) |
         (std::uint32_t(std::uint8_t(s[at + 2])) << 8) | std::uint32_t(std::uint8_t(s[at + 3]));
}

// Byte offsets of the XTC frames, walked here from the format description (magic, natoms, ...,
// byte count at 88), not through the reader.
std::vector<std::size_t> xtc_frame_offsets(const std::string& x) {
  std::vector<std::size_t> at;
  for (std::size_t off = 0; off + 92 <= x.size(); off += 92 + ((be32(x, off + 88) + 3) & ~3u)) at.push_back(off);
  return at;
}

std::string q(const std::filesystem::path& p) {
  std::string s = "'";  // built by appends: GCC 12 warns (-Wrestrict, falsely) on "'" + string
  s += p.string();
  s += "'";
  return s;
}
std::string data(const char* rel) { return q(test::shared_data(rel)); }

// An XTC whose frames 3 and 5 cannot be decoded: precision 0, and a small-difference index
// (header offset 84) outside the table of the xdr3dfcoord scheme.
std::filesystem::path xtc_with_bad_frames(std::size_t& frame3_offset) {
  std::string x = slurp(test::shared_data("mol/traj/md.xtc"));
  auto at = xtc_frame_offsets(x);
  EXPECT_EQ(at.size(), 51u);  // data README
  frame3_offset = at[3];
  std::memset(&x[at[3] + 56], 0, 4);  // precision 0.0f
  std::memset(&x[at[5] + 84], 0x7f, 4);  // smallidx 0x7f7f7f7f
  return write_file("bad_frames.xtc", x);
}

TEST(TrajHardening, Dcd_TwoCopiesConcatenatedReadAsOneTrajectory) {
  const std::string one = slurp(test::shared_data("mol/traj/adk_dims.dcd"));
  auto p = write_file("twice.dcd", one + one);
  auto r = io::open_trajectory(p, 0, uncached());
  EXPECT_EQ(r->frame_count(), 196u);  // 98 + 98 (data README)
  EXPECT_FALSE(r->damage().damaged) << r->damage().message;
  mol::Frame a, b;
  for (std::size_t i : {0, 50, 97}) {
    r->read_frame(i, a);
    r->read_frame(98 + i, b);
    EXPECT_EQ(a.positions, b.positions) << i;
  }
}

TEST(TrajHardening, Dcd_ConcatenatedWithOtherAtomCountIsDamageAtTheSecondHeader) {
  const std::string adk = slurp(test::shared_data("mol/traj/adk_dims.dcd"));
  auto p = write_file("mixed.dcd", adk + slurp(test::shared_data("mol/dcd-cases/nopbc.dcd")));
  auto r = io::open_trajectory(p, 0, uncached());
  EXPECT_EQ(r->frame_count(), 98u);
  ASSERT_TRUE(r->damage().damaged);
  EXPECT_EQ(r->damage().first_bad_frame, 98u);
  EXPECT_EQ(r->damage().byte_offset, adk.size());  // where the second file starts
  EXPECT_NE(r->damage().message.find("byte " + std::to_string(adk.size())), std::string::npos) << r->damage().message;
}

TEST(TrajHardening, Dcd_CorruptRecordMarkerErrorQuotesAnOffsetInsideThatFrame) {
  std::string d = slurp(test::shared_data("mol/traj/adk_dims.dcd"));
  // adk_dims.dcd: 3341 atoms, no cell, 4-byte markers; frame size 3 * (4 * 3341 + 8).
  const std::size_t frame_bytes = 3 * (4 * 3341 + 8), first = d.size() - 98 * frame_bytes;
  const std::size_t frame10 = first + 10 * frame_bytes, y_marker = frame10 + 4 * 3341 + 8;
  d[y_marker] ^= 0x40;
  auto r = io::open_trajectory(write_file("marker.dcd", d), 0, uncached());
  mol::Frame f;
  try {
    r->read_frame(10, f);
    FAIL() << "a corrupt record marker must not decode";
  } catch (const ParseError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("frame 10 at byte " + std::to_string(y_marker)), std::string::npos) << m;
  }
}

TEST(TrajHardening, Dcd_OneCorruptFrameIsSkippedNotTheRestOfTheFile) {
  std::string d = slurp(test::shared_data("mol/traj/adk_dims.dcd"));
  const std::size_t frame_bytes = 3 * (4 * 3341 + 8), first = d.size() - 98 * frame_bytes;
  const std::size_t frame10 = first + 10 * frame_bytes;
  d[frame10 + 1] ^= 0x10;  // the leading marker of frame 10
  auto p = write_file("one_bad.dcd", d);
  auto r = io::open_trajectory(p, 0, uncached());
  EXPECT_EQ(r->frame_count(), 98u);  // was 10, with the 88 frames after it lost
  const auto check = io::check_frames(*r);
  EXPECT_EQ(check.bad_frames, std::vector<std::size_t>{10});
  EXPECT_NE(check.first_damage().find("frame 10 at byte " + std::to_string(frame10)), std::string::npos)
      << check.first_damage();
  auto cli = test::run_command(test::tessera_cmd() + " mol rmsd " + data("mol/traj/adk.psf") + " " + q(p) +
                               " --json --skip-bad-frames");
  ASSERT_EQ(cli.rc, 0) << cli.err;
  EXPECT_EQ(nlohmann::json::parse(cli.out)["rmsd_angstrom"].size(), 97u);
}

TEST(TrajHardening, Xtc_UndecodableFramesAreErrorsNamingFrameAndByte) {
  std::size_t off3 = 0;
  auto p = xtc_with_bad_frames(off3);
  auto r = io::open_trajectory(p, 0, uncached());
  mol::Frame f;
  try {
    r->read_frame(3, f);
    FAIL() << "precision 0 must not decode";
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("frame 3 at byte " + std::to_string(off3)), std::string::npos) << e.what();
  }
  auto check = io::check_frames(*r);
  EXPECT_EQ(check.bad_frames, (std::vector<std::size_t>{3, 5}));
  EXPECT_EQ(check.readable_count(), 49u);
  EXPECT_EQ(io::describe_frames({1, 2, 3, 7, 9, 10}), "1-3, 7, 9-10");
}

TEST(TrajHardening, PlaybackOfAnUndecodableFrameGivesTheLocatedError) {
  std::size_t off3 = 0;
  mol::FrameSource source(io::open_trajectory(xtc_with_bad_frames(off3), 0, uncached()));
  EXPECT_EQ(source.request(2)->positions.size(), 17411u);
  try {
    source.request(3);
    FAIL() << "frame 3 cannot be decoded";
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("frame 3 at byte " + std::to_string(off3)), std::string::npos) << e.what();
  }
  EXPECT_EQ(source.request(4)->positions.size(), 17411u);  // the frames after it still play
}

TEST(TrajHardening, NonFinitePositionIsAFrameErrorInEveryFormat) {
  // PDB frames: atom 3 of frame 2 becomes nan.
  std::string pdb = slurp(test::shared_data("mol/pdb/nmr_neopetrosiamide.pdb"));
  std::size_t model = 0, pos = 0;
  for (int k = 0; k < 3; ++k) model = pdb.find("\nMODEL", model + 1);
  pos = pdb.find("\nATOM", model);
  pos = pdb.find("\nATOM", pos + 1);
  pos = pdb.find("\nATOM", pos + 1);
  pdb.replace(pos + 1 + 30, 8, "     nan");
  // DCD: the x of atom 1 in frame 4 becomes +inf.
  std::string dcd = slurp(test::shared_data("mol/traj/adk_dims.dcd"));
  const std::size_t frame_bytes = 3 * (4 * 3341 + 8), first = dcd.size() - 98 * frame_bytes;
  const float inf = INFINITY;
  std::memcpy(&dcd[first + 4 * frame_bytes + 4], &inf, 4);
  for (auto [name, bytes, frame, atom] : {std::tuple{"nan.pdb", pdb, 2, 3}, std::tuple{"inf.dcd", dcd, 4, 1}}) {
    SCOPED_TRACE(name);
    auto r = io::open_trajectory(write_file(name, bytes), 0, uncached());
    mol::Frame f;
    r->read_frame(frame - 1, f);
    try {
      r->read_frame(std::size_t(frame), f);
      FAIL() << "a non-finite position must not reach an analysis";
    } catch (const ParseError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("frame " + std::to_string(frame) + " at byte"), std::string::npos) << m;
      EXPECT_NE(m.find("atom " + std::to_string(atom) + " "), std::string::npos) << m;
    }
  }
}

TEST(TrajHardening, FifoAndDirectoryAreRefusedWithoutBlocking) {
  const auto dir = test::case_dir("mol_traj_hardening");
  const auto fifo = dir / "pipe.xtc";
  std::filesystem::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  try {
    io::open_trajectory(fifo, 0, uncached());
    FAIL() << "a FIFO must be refused";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("FIFO"), std::string::npos) << e.what();
  }
  std::filesystem::create_directories(dir / "folder.dcd");
  try {
    io::open_trajectory(dir / "folder.dcd", 0, uncached());
    FAIL() << "a directory must be refused";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("directory"), std::string::npos) << e.what();
  }
}

TEST(TrajHardening, Cli_RmsfAndRmsdOnUndecodableFramesExit1WithTheLocationAndNoOutput) {
  std::size_t off3 = 0;
  auto p = xtc_with_bad_frames(off3);
  for (const char* cmd : {"rmsf", "rmsd"}) {
    SCOPED_TRACE(cmd);
    auto r = test::run_command(test::tessera_cmd() + " mol " + cmd + " " + data("mol/traj/md.gro") + " " + q(p));
    EXPECT_EQ(r.rc, 1) << r.err;  // was a segfault (rmsf) and exit 0 with frames 0-2 (rmsd)
    EXPECT_NE(r.err.find("frame 3 at byte " + std::to_string(off3)), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "");
  }
}

TEST(TrajHardening, Cli_TextRmsdOnATruncatedFileIsAnErrorNotASilentStop) {
  std::string d = slurp(test::shared_data("mol/traj/adk_dims.dcd"));
  auto p = write_file("cut.dcd", d.substr(0, 2000000));
  auto r = test::run_command(test::tessera_cmd() + " mol rmsd " + data("mol/traj/adk.psf") + " " + q(p));
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("cut.dcd: frame 49 at byte"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
}

TEST(TrajHardening, Cli_SkipBadFramesAnalysesTheRestAndSaysWhich) {
  std::size_t off3 = 0;
  auto p = xtc_with_bad_frames(off3);
  const std::string args = data("mol/traj/md.gro") + " " + q(p) + " --sel 'name CA' --json";
  auto bad = test::run_command(test::tessera_cmd() + " mol rmsd " + args + " --skip-bad-frames");
  auto good = test::run_command(test::tessera_cmd() + " mol rmsd " + data("mol/traj/md.gro") + " " +
                                data("mol/traj/md.xtc") + " --sel 'name CA' --json");
  ASSERT_EQ(bad.rc, 0) << bad.err;
  ASSERT_EQ(good.rc, 0) << good.err;
  EXPECT_NE(bad.err.find("skipped 2 damaged frame(s) of 51 (3, 5)"), std::string::npos) << bad.err;
  auto jb = nlohmann::json::parse(bad.out), jg = nlohmann::json::parse(good.out);
  EXPECT_EQ(jb["skipped_frames"], nlohmann::json({3, 5}));
  ASSERT_EQ(jb["rmsd_angstrom"].size(), 49u);
  // Leaving frames out changes no other frame's value (the reference is frame 0 in both).
  std::size_t k = 0;
  for (std::size_t i = 0; i < 51; ++i) {
    if (i == 3 || i == 5) continue;
    EXPECT_EQ(jb["file_frames"][k], i);
    EXPECT_DOUBLE_EQ(double(jb["rmsd_angstrom"][k]), double(jg["rmsd_angstrom"][i])) << i;
    ++k;
  }
  auto rmsf = test::run_command(test::tessera_cmd() + " mol rmsf " + args + " --skip-bad-frames");
  ASSERT_EQ(rmsf.rc, 0) << rmsf.err;
  EXPECT_EQ(nlohmann::json::parse(rmsf.out)["frames"], 49);
}

TEST(TrajHardening, Cli_InfoReportsReadableFramesAndTheFirstDamage) {
  std::size_t off3 = 0;
  auto p = xtc_with_bad_frames(off3);
  auto r = test::run_command(test::tessera_cmd() + " mol info " + data("mol/traj/md.gro") + " " + q(p) + " --json");
  EXPECT_EQ(r.rc, 1);
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["frames"], 49);
  EXPECT_EQ(j["frames_indexed"], 51);
  EXPECT_EQ(j["damaged_frames"], nlohmann::json({3, 5}));
  EXPECT_NE(j["damage"].get<std::string>().find("frame 3 at byte " + std::to_string(off3)), std::string::npos);
  auto s = test::run_command(test::tessera_cmd() + " mol info " + data("mol/traj/md.gro") + " " + q(p) +
                             " --json --skip-bad-frames");
  EXPECT_EQ(s.rc, 0) << s.err;
  EXPECT_NE(s.err.find("skipped 2 damaged frame(s)"), std::string::npos) << s.err;
}

}  // namespace
}  // namespace tessera
