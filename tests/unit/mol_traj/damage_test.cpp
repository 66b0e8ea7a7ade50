// Truncated and corrupt files: play up to the last good frame, say where it broke, never crash.
#include <filesystem>
#include <fstream>
#include <random>

#include <gtest/gtest.h>
#include "file_text.hpp"

#include "test_paths.hpp"
#include "tessera/io/traj/open_trajectory.hpp"

namespace tessera {
namespace {

io::TrajectoryOpenOptions no_cache() {
  io::TrajectoryOpenOptions o;
  o.use_index_cache = false;
  return o;
}

using tessera::test::slurp;

std::filesystem::path write_copy(const std::string& name, const std::string& bytes) {
  auto p = test::case_dir("mol_traj_damage") / name;
  std::ofstream(p, std::ios::binary | std::ios::trunc).write(bytes.data(), std::streamsize(bytes.size()));
  return p;
}

// Cuts each file in the middle of a frame and checks the reader keeps exactly the frames before.
struct CutCase {
  const char* rel;
  std::size_t cut_frame;
};

TEST(TrajDamage, TruncatedFilePlaysUpToLastGoodFrameAndSaysWhere) {
  for (CutCase c : {CutCase{"mol/traj/md.xtc", 30}, CutCase{"mol/traj/adk_dims.dcd", 50},
                    CutCase{"mol/dcd-cases/mrmd_h2so4-64bit-be.dcd", 20}, CutCase{"mol/dcd-cases/water.pdb", 40},
                    CutCase{"mol/pdb/nmr_neopetrosiamide.pdb", 10}}) {
    SCOPED_TRACE(c.rel);
    auto src = test::shared_data(c.rel);
    auto full = io::open_trajectory(src, 0, no_cache());
    ASSERT_GT(full->frame_count(), c.cut_frame + 1);
    // Locate the cut: the byte where frame cut_frame starts in the full file, plus a bit.
    mol::Frame f, g;
    std::string bytes = slurp(src);
    // Binary search the smallest prefix that still holds cut_frame+1 complete frames.
    std::size_t lo = 0, hi = bytes.size();
    while (hi - lo > 1) {
      std::size_t mid = (lo + hi) / 2;
      auto p = write_copy("probe" + src.extension().string(), bytes.substr(0, mid));
      std::size_t n = 0;
      try { n = io::open_trajectory(p, 0, no_cache())->frame_count(); } catch (const Error&) {}
      (n >= c.cut_frame + 1 ? hi : lo) = mid;
    }
    // hi: just enough for cut_frame+1 frames; cutting a few bytes less leaves cut_frame frames.
    auto p = write_copy("cut" + src.extension().string(), bytes.substr(0, hi - 3));
    auto r = io::open_trajectory(p, 0, no_cache());
    EXPECT_EQ(r->frame_count(), c.cut_frame);
    ASSERT_TRUE(r->damage().damaged);
    EXPECT_EQ(r->damage().first_bad_frame, c.cut_frame);
    EXPECT_FALSE(r->status().ok());
    EXPECT_NE(r->damage().message.find("frame " + std::to_string(c.cut_frame)), std::string::npos) << r->damage().message;
    EXPECT_LT(r->damage().byte_offset, hi);
    // The good frames read exactly as in the intact file.
    for (std::size_t i : {std::size_t(0), c.cut_frame - 1}) {
      r->read_frame(i, f);
      full->read_frame(i, g);
      ASSERT_EQ(f.positions.size(), g.positions.size());
      EXPECT_EQ(f.positions.back(), g.positions.back());
    }
  }
}

TEST(TrajDamage, CorruptXtcBytesNeverCrash) {
  auto src = test::shared_data("mol/traj/tip3p_300K_1ATM.xtc");
  std::string good = slurp(src);
  std::mt19937 rng(7);
  int threw = 0, opened = 0;
  for (int trial = 0; trial < 60; ++trial) {
    std::string bad = good.substr(0, 40000);
    for (int k = 0; k < 1 + trial % 5; ++k) bad[std::uniform_int_distribution<std::size_t>(0, bad.size() - 1)(rng)] ^= char(1 + rng() % 255);
    auto p = write_copy("corrupt.xtc", bad);
    try {
      auto r = io::open_trajectory(p, 0, no_cache());
      ++opened;
      mol::Frame f;
      for (std::size_t i = 0; i < r->frame_count(); ++i) {
        try {
          r->read_frame(i, f);
          ASSERT_EQ(f.positions.size(), r->atom_count());
        } catch (const ParseError& e) {
          ++threw;
          EXPECT_NE(std::string(e.what()).find("byte"), std::string::npos) << e.what();
        }
      }
    } catch (const ParseError&) {
      ++threw;
    }
  }
  EXPECT_GT(opened, 0);
  EXPECT_GT(threw, 0);  // corruption is noticed, not silently decoded, at least sometimes
}

// Every outcome on a cut or corrupted file is either a located error or frames that are right.
// A cut file keeps exactly the frames of the intact file before the cut (bit for bit) and reports
// the first frame it lost; an error names the file, and a frame error names the frame.
TEST(TrajDamage, CutOrCorruptFilesGiveTheIntactFramesOrALocatedError) {
  std::mt19937 rng(11);
  for (const char* rel : {"mol/dcd-cases/fixed-atoms.dcd", "mol/dcd-cases/mrmd_h2so4-64bit-be.dcd",
                          "mol/dcd-cases/withpbc.dcd", "mol/pdb/nmr_neopetrosiamide.pdb", "mol/traj/md.xtc"}) {
    SCOPED_TRACE(rel);
    const auto src = test::shared_data(rel);
    auto intact = io::open_trajectory(src, 0, no_cache());
    ASSERT_FALSE(intact->damage().damaged);
    std::vector<mol::Frame> frames(intact->frame_count());
    for (std::size_t i = 0; i < frames.size(); ++i) intact->read_frame(i, frames[i]);
    const std::string good = slurp(src);
    const std::string ext = std::filesystem::path(rel).extension().string();
    int cut_opened = 0, cut_refused = 0, flipped_opened = 0, frame_errors = 0;
    for (int trial = 0; trial < 40; ++trial) {
      const bool cut = trial % 2;
      std::string bad = good.substr(0, std::min<std::size_t>(good.size(), 120000));
      if (cut) bad.resize(std::uniform_int_distribution<std::size_t>(0, bad.size() - 1)(rng));
      else
        for (int k = 0; k < 3; ++k) bad[std::uniform_int_distribution<std::size_t>(0, bad.size() - 1)(rng)] ^= char(1 + rng() % 255);
      const auto p = write_copy("corrupt" + ext, bad);
      SCOPED_TRACE("trial " + std::to_string(trial) + (cut ? ": cut at byte " + std::to_string(bad.size()) : ": 3 bytes flipped"));
      std::unique_ptr<mol::TrajectoryReader> r;
      try {
        r = io::open_trajectory(p, intact->atom_count(), no_cache());  // as the structure gives it
      } catch (const Error& e) {
        // issue 9: header errors will also say "byte N"; today they name the file.
        EXPECT_NE(std::string(e.what()).find(p.filename().string()), std::string::npos) << e.what();
        (cut ? cut_refused : frame_errors)++;
        continue;
      }
      ASSERT_EQ(r->atom_count(), intact->atom_count());
      if (cut) {
        ++cut_opened;
        ASSERT_LE(r->frame_count(), frames.size());
        for (std::size_t i = 0; i < r->frame_count(); ++i) {
          mol::Frame f;
          r->read_frame(i, f);
          ASSERT_EQ(f.positions, frames[i].positions) << "frame " << i << " of the cut file";
        }
        if (r->damage().damaged) {
          EXPECT_EQ(r->damage().first_bad_frame, r->frame_count());
          EXPECT_NE(r->damage().message.find("frame " + std::to_string(r->frame_count())), std::string::npos) << r->damage().message;
        } else {
          // Cut exactly between frames: whole frames are left, a strict prefix of the intact file's.
          EXPECT_LT(r->frame_count(), frames.size());
        }
      } else {
        ++flipped_opened;
        for (std::size_t i = 0; i < r->frame_count(); ++i) {
          mol::Frame f;
          try {
            r->read_frame(i, f);
            ASSERT_EQ(f.positions.size(), r->atom_count());
            // issue 9: non-finite coordinates from a flipped byte will be an error naming the atom.
          } catch (const Error& e) {
            ++frame_errors;
            EXPECT_NE(std::string(e.what()).find("frame " + std::to_string(i)), std::string::npos) << e.what();
          }
        }
      }
    }
    EXPECT_GT(cut_opened, 0);
    EXPECT_EQ(cut_opened + cut_refused, 20);
    EXPECT_GT(flipped_opened, 0);
  }
}

TEST(TrajDamage, AtomCountMismatchAndUnknownFormatAreErrors) {
  EXPECT_THROW(io::open_trajectory(test::shared_data("mol/traj/md.xtc"), 17410, no_cache()), Error);
  EXPECT_THROW(io::open_trajectory(test::shared_data("mol/traj/adk.psf"), 0, no_cache()), Error);
  EXPECT_THROW(io::open_trajectory(test::out_dir() / "does-not-exist.xtc", 0, no_cache()), Error);
  auto p = write_copy("garbage.dcd", std::string(200, 'x'));
  EXPECT_THROW(io::open_trajectory(p, 0, no_cache()), ParseError);
}

// A file whose first frame is already damaged: the error names the file once, then the frame.
TEST(TrajDamage, FirstFrameDamageNamesTheFileOnce) {
  std::string bytes = slurp(test::shared_data("mol/traj/md.xtc"));
  bytes[4] = bytes[5] = bytes[6] = char(0xff);  // the atom count of frame 0 no longer matches its copy
  const auto p = write_copy("first_frame_bad.xtc", bytes);
  try {
    io::open_trajectory(p, 0, no_cache());
    FAIL() << "a file without one readable frame must not open";
  } catch (const ParseError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.find("first_frame_bad.xtc"), m.rfind("first_frame_bad.xtc")) << m;
    EXPECT_NE(m.find("frame 0 at byte 0"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace tessera

namespace tessera {

// DCD frames are read through a mapping of the file; a file cut while it is open (a simulation
// restarted over its output) must give the usual error on the frames that are gone, not SIGBUS.
TEST(TrajDamage, DcdCutWhileOpenGivesAnErrorNotACrash) {
  const auto p = test::case_dir("mol_traj_damage") / "cut_while_open.dcd";
  std::filesystem::copy_file(test::shared_data("mol/traj/adk_dims.dcd"), p, std::filesystem::copy_options::overwrite_existing);
  auto r = io::open_trajectory(p, 0, []{ io::TrajectoryOpenOptions o; o.use_index_cache = false; return o; }());
  mol::Frame first, again;
  r->read_frame(0, first);
  r->read_frame(r->frame_count() - 1, again);  // maps the whole file
  std::filesystem::resize_file(p, std::filesystem::file_size(p) / 2);
  EXPECT_THROW(r->read_frame(r->frame_count() - 1, again), Error);
  r->read_frame(0, again);  // what is left still reads, and is what it was
  EXPECT_EQ(again.positions, first.positions);
}

}  // namespace tessera
