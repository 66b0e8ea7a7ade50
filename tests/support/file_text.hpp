#pragma once
// A whole file as bytes, for tests that compare or damage what a command wrote.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace tessera::test {

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream is(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(is), {}};
}

}  // namespace tessera::test
