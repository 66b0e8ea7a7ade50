#pragma once
// Helpers shared by the io/dti tests: the shared data paths, a scratch folder per test case, and
// an expectation that a call throws tessera::Error whose message names the file.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "tessera/core/status.hpp"
#include "test_paths.hpp"

namespace tessera::test::dti_io {

inline std::filesystem::path dti_data(const std::string& rel) { return shared_data("dti/" + rel); }
inline std::filesystem::path tensor_nrrd() { return dti_data("small_64D_tensor/small_64D_dti.nhdr"); }
inline std::filesystem::path tensor_nifti() { return dti_data("small_64D_tensor/small_64D_dti_tensor.nii"); }
inline std::filesystem::path fa_nifti() { return dti_data("small_64D_tensor/small_64D_fa.nii"); }

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
inline void spit(const std::filesystem::path& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary);
  out << bytes;
}

/// Runs f, expects tessera::Error with the file's name and `fragment` in the message.
template <class F>
std::string expect_error(F&& f, const std::filesystem::path& file, const std::string& fragment = "") {
  try {
    f();
  } catch (const tessera::Error& e) {
    const std::string msg = e.what();
    if (std::getenv("TESSERA_SHOW_ERRORS")) std::printf("  error: %s\n", msg.c_str());  // to review the wording
    EXPECT_NE(msg.find(file.filename().string()), std::string::npos) << msg;
    if (!fragment.empty()) {
      EXPECT_NE(msg.find(fragment), std::string::npos) << msg;
    }
    return msg;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not a tessera::Error: " << e.what();
    return {};
  }
  ADD_FAILURE() << "no error for " << file;
  return {};
}

}  // namespace tessera::test::dti_io
