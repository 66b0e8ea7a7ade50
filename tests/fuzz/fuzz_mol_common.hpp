#pragma once
// Shared bodies of the molecular libFuzzer targets (fuzz_mol_*.cpp structures, fuzz_traj_*.cpp
// trajectories, fuzz_sel.cpp selections). Any exception other than tessera::Error, a sanitizer
// report, a timeout or a broken invariant (__builtin_trap) is a bug; tests/unit/mol_struct and
// tests/unit/mol_traj replay the corpora through the normal build.
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

#include "fuzz_input_file.hpp"
#include "tessera/core/status.hpp"
#include "tessera/io/mol/structure.hpp"
#include "tessera/io/traj/frame_check.hpp"
#include "tessera/io/traj/open_trajectory.hpp"
#include "tessera/mol/selection/selection.hpp"

namespace tessera::fuzz {

inline bool finite(const glm::vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

inline void structure(const std::uint8_t* data, std::size_t size, io::StructureFormat format) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (bool drop : {false, true}) {
    try {
      io::StructureReadParams p;
      p.drop_nonfinite = drop;
      const mol::Molecule m = io::read_structure_text(text, format, "fuzz", p);
      if (m.has_coordinates)
        for (const auto& x : m.positions)
          if (!finite(x)) __builtin_trap();  // a non-finite atom got through
    } catch (const Error&) {
    }
  }
}

// Trajectory readers take a path: the input goes through a file of this process.
inline void trajectory(const std::uint8_t* data, std::size_t size, const char* ext) {
  const auto file = input_file(data, size, "tessera-fuzz-", ext);
  if (!file) return;
  const std::filesystem::path& path = *file;
  try {
    io::TrajectoryOpenOptions opt;
    opt.use_index_cache = false;
    auto reader = io::open_trajectory(path, 0, opt);
    const io::FrameCheckResult check = io::check_frames(*reader);
    if (check.bad_frames.size() > reader->frame_count()) __builtin_trap();
    mol::Frame f;
    for (std::size_t i : check.readable_frames()) {
      reader->read_frame(i, f);
      if (f.positions.size() != reader->atom_count()) __builtin_trap();
      for (const auto& x : f.positions)
        if (!finite(x)) __builtin_trap();
    }
  } catch (const Error&) {
  }
  std::filesystem::remove(path);
}

}  // namespace tessera::fuzz
