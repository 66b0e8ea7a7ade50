#pragma once
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace tessera::test {

inline std::filesystem::path source_dir(const std::string& rel = "") { return std::filesystem::path(TESSERA_SOURCE_DIR) / rel; }
/// ../shared/data beside the checkout: the real data the tests run on.
inline std::filesystem::path shared_data(const std::string& rel = "") { return std::filesystem::path(TESSERA_SHARED_DATA_DIR) / rel; }
inline std::filesystem::path exe() { return TESSERA_EXE; }
/// Scratch folder for a test's outputs (actual/diff images, written files).
inline std::filesystem::path out_dir(const std::string& sub = "") {
  auto p = std::filesystem::path(TESSERA_BINARY_DIR) / "test-out" / sub;
  std::filesystem::create_directories(p);
  return p;
}

/// A scratch folder of the running test case alone: ctest runs every case as its own process, in
/// parallel, so files named alike in two cases must not share a folder.
inline std::filesystem::path case_dir(const std::string& sub) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "no-test";
  for (char& c : name)
    if (c == '/') c = '_';
  return out_dir(sub + "/" + name);
}

}  // namespace tessera::test
