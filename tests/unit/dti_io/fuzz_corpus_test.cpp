// Replays the io/dti fuzz corpora (tests/fuzz/corpus/dti_*/, seeds from tests/fuzz/make_dti_seeds.py
// plus whatever fuzzing adds) through the normal build: every input reads or fails with a
// tessera::Error naming the file, and the seeds, all valid files, read.
#include <gtest/gtest.h>

#include <algorithm>

#include "dti_io_test_support.hpp"
#include "tessera/io/dti/scalar_reader.hpp"
#include "tessera/io/dti/tensor_reader.hpp"
#include "tessera/io/dti/trk.hpp"

namespace tessera::test::dti_io {
namespace {

namespace io = tessera::io::dti;

std::vector<std::filesystem::path> corpus(const char* name) {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(source_dir(std::string("tests/fuzz/corpus/") + name)))
    if (e.is_regular_file()) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

// Runs read on a copy named with the format's ending (libFuzzer names its finds by hash);
// returns whether it read.
template <class Read>
bool replay(const std::filesystem::path& src, const char* ext, Read&& read) {
  const auto p = case_dir("dti_io") / (std::string("input") + ext);
  std::filesystem::copy_file(src, p, std::filesystem::copy_options::overwrite_existing);
  try {
    read(p);
    return true;
  } catch (const tessera::Error& e) {
    if (std::getenv("TESSERA_SHOW_ERRORS")) std::printf("  error: %s\n", e.what());
    EXPECT_NE(std::string(e.what()).find(p.filename().string()), std::string::npos) << e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << src << ": not a tessera::Error: " << e.what();
  }
  return false;
}

bool is_seed(const std::filesystem::path& p) { return p.extension() == ".trk" || p.extension() == ".nrrd" || p.extension() == ".nii"; }

TEST(DtiFuzzCorpus, TrkInputsReadOrFailNamingTheFile) {
  const auto files = corpus("dti_trk");
  EXPECT_GE(files.size(), 5u);
  for (const auto& f : files) {
    SCOPED_TRACE(f.string());
    std::size_t tracks = 0;
    const bool ok = replay(f, ".trk", [&](const std::filesystem::path& p) { tracks = io::read_trk(p).track_count(); });
    if (is_seed(f)) {
      EXPECT_TRUE(ok);
      EXPECT_EQ(tracks, 2u);
    }
  }
}

TEST(DtiFuzzCorpus, VolumeInputsReadOrFailNamingTheFile) {
  for (const char* name : {"dti_nrrd", "dti_nifti"}) {
    const char* ext = name == std::string("dti_nrrd") ? ".nrrd" : ".nii";
    const auto files = corpus(name);
    EXPECT_GE(files.size(), 2u);
    for (const auto& f : files) {
      SCOPED_TRACE(f.string());
      const bool tensor = replay(f, ext, [](const std::filesystem::path& p) { io::read_tensor_volume(p); });
      const bool scalar = replay(f, ext, [](const std::filesystem::path& p) { io::read_scalar_volume(p); });
      if (is_seed(f)) {
        EXPECT_TRUE(tensor != scalar) << "a seed is a tensor or a scalar volume";
      }
    }
  }
}

}  // namespace
}  // namespace tessera::test::dti_io
