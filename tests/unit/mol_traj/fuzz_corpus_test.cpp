// Replays the fuzz corpora of the trajectory readers (tests/fuzz/corpus/traj_*/) through the
// normal build: every input opens and reads its readable frames, or fails with a tessera::Error
// naming the file and the frame or byte; damage is reported the same way.
#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "test_paths.hpp"
#include "tessera/io/traj/frame_check.hpp"
#include "tessera/io/traj/open_trajectory.hpp"

namespace tessera {
namespace {

bool names_place(const std::string& m) {
  return m.find("byte ") != std::string::npos || m.find("frame ") != std::string::npos;
}

TEST(FuzzCorpus, TrajectoryInputsReadOrFailWithFrameAndByte) {
  io::TrajectoryOpenOptions opt;
  opt.use_index_cache = false;
  for (const char* dir : {"traj_dcd", "traj_xtc", "traj_trr", "traj_pdb", "traj_gro"}) {
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(test::source_dir(std::string("tests/fuzz/corpus/") + dir)))
      if (e.is_regular_file()) files.push_back(e.path());
    EXPECT_FALSE(files.empty()) << dir;
    std::sort(files.begin(), files.end());
    const std::string ext = std::string(".") + (dir + 5);
    for (const auto& src : files) {
      SCOPED_TRACE(src.string());
      // The readers pick the format by extension; corpus files keep libFuzzer's names.
      const auto p = test::out_dir("mol_traj_fuzz_corpus") / ("input" + ext);
      std::filesystem::copy_file(src, p, std::filesystem::copy_options::overwrite_existing);
      try {
        auto r = io::open_trajectory(p, 0, opt);
        const auto check = io::check_frames(*r);
        if (check.damaged()) {
          EXPECT_TRUE(names_place(check.first_damage())) << check.first_damage();
        }
        mol::Frame f;
        for (std::size_t i : check.readable_frames()) {
          r->read_frame(i, f);
          ASSERT_EQ(f.positions.size(), r->atom_count());
          for (const auto& x : f.positions) ASSERT_TRUE(std::isfinite(x.x + x.y + x.z));
        }
      } catch (const Error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("input" + ext), std::string::npos) << m;
        EXPECT_TRUE(names_place(m)) << m;
      } catch (const std::exception& e) {
        ADD_FAILURE() << "foreign exception: " << e.what();
      }
    }
  }
}

}  // namespace
}  // namespace tessera
