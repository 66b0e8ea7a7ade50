#pragma once
// Golden-image comparison: a pixel differs when any channel differs by more than max_channel_diff;
// the image matches when at most max_bad_fraction of its pixels differ. References live in
// tests/golden/<name>.png; on failure the actual and a diff image are written to the build tree.
// TESSERA_UPDATE_GOLDEN=1 rewrites the references instead (then review and commit them).
#include <cstdlib>
#include <string>

#include "tessera/core/image.hpp"

namespace tessera::test {

struct GoldenTolerance {
  int max_channel_diff = 8;
  double max_bad_fraction = 0.001;
};

struct GoldenOutcome {
  bool matched = false;
  std::string message;  // why not, where the actual/diff images are
};

GoldenOutcome compare_with_golden(const Image& actual, const std::string& name, const GoldenTolerance& tol = {});

inline bool updating_goldens() {
  const char* v = std::getenv("TESSERA_UPDATE_GOLDEN");
  return v && std::string(v) == "1";
}

}  // namespace tessera::test
