// Deterministic damage of real files (fixed seed): truncation, 1-3 flipped bytes, a run of NUL
// bytes, a doubled or removed block. Every outcome must be a tessera::Error naming the file or a
// result that is still valid (consistent sizes, finite points, finite tensors inside the mask);
// a foreign exception or an invalid result fails. The counts are printed.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "dti_io_test_support.hpp"
#include "tessera/io/dti/scalar_reader.hpp"
#include "tessera/io/dti/tensor_reader.hpp"
#include "tessera/io/dti/trk.hpp"
#include "tessera/io/dti/trx.hpp"

namespace tessera::test::dti_io {
namespace {

namespace io = tessera::io::dti;

std::string mutate(const std::string& in, std::mt19937& rng) {
  std::string s = in;
  auto at = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n ? n - 1 : 0)(rng); };
  switch (rng() % 5) {
    case 0:
      s.resize(at(s.size()));
      break;
    case 1:
      for (int k = 0, n = 1 + int(rng() % 3); k < n && !s.empty(); ++k) s[at(s.size())] ^= char(1u << (rng() % 8));
      break;
    case 2:
      if (!s.empty()) {
        const std::size_t p = at(s.size());
        s.replace(p, std::min<std::size_t>(1 + rng() % 16, s.size() - p), std::string(1 + rng() % 16, '\0'));
      }
      break;
    case 3: {
      const std::size_t p = at(s.size()), n = std::min<std::size_t>(1 + rng() % 4096, s.size() - p);
      s.insert(p, s.substr(p, n));
      break;
    }
    default: {
      const std::size_t p = at(s.size());
      s.erase(p, std::min<std::size_t>(1 + rng() % 4096, s.size() - p));
    }
  }
  return s;
}

struct Tally {
  int errors = 0, valid = 0;
};

// `check` reads the file and returns false for an invalid result.
template <class Check>
Tally campaign(const std::filesystem::path& base, const char* ext, int count, Check&& check) {
  const std::string good = slurp(base);
  std::mt19937 rng(20261217);
  Tally t;
  const auto f = case_dir("dti_io") / (std::string("mutant") + ext);
  for (int i = 0; i < count; ++i) {
    spit(f, mutate(good, rng));
    try {
      if (check(f)) ++t.valid;
      else ADD_FAILURE() << base << " mutation " << i << ": invalid result accepted";
    } catch (const tessera::Error& e) {
      if (std::string(e.what()).find(f.filename().string()) == std::string::npos)
        ADD_FAILURE() << "mutation " << i << ": error without the file name: " << e.what();
      ++t.errors;
    } catch (const std::exception& e) {
      ADD_FAILURE() << base << " mutation " << i << ": foreign exception " << e.what();
    }
  }
  std::printf("  %-28s %4d mutations: %4d errors naming the file, %4d valid results\n", base.filename().c_str(), count,
              t.errors, t.valid);
  return t;
}

bool valid_tensors(const std::filesystem::path& f) {
  const auto v = io::read_tensor_volume(f);
  if (v.tensors.size() != v.grid.voxel_count() || v.mask.size() != v.grid.voxel_count()) return false;
  for (std::size_t i = 0; i < v.tensors.size(); ++i)
    if (v.mask[i] && !v.tensors[i].finite()) return false;
  return v.grid.voxel_to_world.allFinite();
}

bool valid_tracks(const tessera::dti::Tracks& t) {
  if (t.offsets.empty() || t.offsets.front() != 0 || t.offsets.back() != t.points.size()) return false;
  for (std::size_t i = 1; i < t.offsets.size(); ++i)
    if (t.offsets[i] < t.offsets[i - 1]) return false;
  for (const auto& p : t.points)
    if (!p.allFinite()) return false;
  return true;
}

TEST(DtiMutation, TensorVolumes) {
  campaign(tensor_nifti(), ".nii", 300, valid_tensors);
  campaign(source_dir("tests/fuzz/corpus/dti_nrrd/masked_ras.nrrd"), ".nrrd", 300, valid_tensors);
  campaign(source_dir("tests/fuzz/corpus/dti_nrrd/lps_last.nrrd"), ".nrrd", 300, valid_tensors);
}

TEST(DtiMutation, ScalarVolumes) {
  campaign(fa_nifti(), ".nii", 300, [](const std::filesystem::path& f) {
    const auto v = io::read_scalar_volume(f);
    return v.values.size() == v.grid.voxel_count() && v.grid.voxel_to_world.allFinite();
  });
}

TEST(DtiMutation, Tracks) {
  campaign(dti_data("dipy_small_25/EuDX_small_25.trk"), ".trk", 400,
           [](const std::filesystem::path& f) { return valid_tracks(io::read_trk(f)); });
  const auto trx = case_dir("dti_io") / "base.trx";
  io::write_trx(trx, io::read_trk(dti_data("dipy_small_25/EuDX_small_25.trk")));
  campaign(trx, ".trx", 400, [](const std::filesystem::path& f) { return valid_tracks(io::read_trx(f)); });
}

}  // namespace
}  // namespace tessera::test::dti_io
