#pragma once
// Runs tests/scripts/mol_traj_oracle.py (MDAnalysis) once per build tree and loads its output.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_paths.hpp"

namespace tessera::test {

struct RefFrame {
  double time = 0;
  float box[6] = {0, 0, 0, 0, 0, 0};
  std::vector<float> xyz;
};

inline const std::filesystem::path& oracle_dir() {
  static const std::filesystem::path dir = [] {
    auto d = out_dir("mol_traj_ref");
    // ctest may run several of these tests at once: one generates, the others wait.
    int lock = ::open((d / ".lock").c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0644);
    if (lock >= 0) ::flock(lock, LOCK_EX);
    auto script = source_dir("tests/scripts/mol_traj_oracle.py");
    auto manifest = d / "manifest.json";
    std::error_code ec;
    if (!std::filesystem::exists(manifest) ||
        std::filesystem::last_write_time(manifest, ec) < std::filesystem::last_write_time(script, ec)) {
      std::string cmd = "/usr/bin/python3 '" + script.string() + "' '" + shared_data().string() + "' '" +
                        d.string() + "' > '" + (d / "oracle.log").string() + "' 2>&1";
      if (std::system(cmd.c_str()) != 0) {
        std::filesystem::remove(manifest, ec);
        ADD_FAILURE() << "MDAnalysis oracle failed: see " << (d / "oracle.log");
      }
    }
    if (lock >= 0) ::close(lock);  // releases the flock
    return d;
  }();
  return dir;
}

inline nlohmann::json oracle_manifest() {
  std::ifstream is(oracle_dir() / "manifest.json");
  if (!is) return nlohmann::json::object();
  return nlohmann::json::parse(is);
}

inline std::vector<RefFrame> load_reference(const std::string& file, std::int32_t& natoms) {
  std::ifstream is(oracle_dir() / file, std::ios::binary);
  std::int32_t nframes = 0;
  is.read(reinterpret_cast<char*>(&natoms), 4);
  is.read(reinterpret_cast<char*>(&nframes), 4);
  std::vector<RefFrame> frames(std::size_t(std::max(nframes, 0)));
  for (auto& f : frames) {
    is.read(reinterpret_cast<char*>(&f.time), 8);
    is.read(reinterpret_cast<char*>(f.box), 24);
    f.xyz.resize(std::size_t(natoms) * 3);
    is.read(reinterpret_cast<char*>(f.xyz.data()), std::streamsize(f.xyz.size() * 4));
  }
  if (!is) frames.clear();
  return frames;
}

}  // namespace tessera::test
