#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "golden.hpp"
#include "tessera/io/png.hpp"
#include "test_paths.hpp"

namespace tessera::test {

GoldenOutcome compare_with_golden(const Image& actual, const std::string& name, const GoldenTolerance& tol) {
  auto ref_path = source_dir("tests/golden") / (name + ".png");
  if (updating_goldens()) {
    io::write_png(ref_path, actual);
    return {true, "updated " + ref_path.string()};
  }
  if (!std::filesystem::exists(ref_path)) return {false, "no reference " + ref_path.string() + " (run with TESSERA_UPDATE_GOLDEN=1)"};
  Image ref = io::read_png(ref_path);
  auto out = out_dir("golden");
  if (ref.width != actual.width || ref.height != actual.height) {
    io::write_png(out / (name + ".actual.png"), actual);
    return {false, "size " + std::to_string(actual.width) + "x" + std::to_string(actual.height) + " differs from reference " +
                       std::to_string(ref.width) + "x" + std::to_string(ref.height)};
  }
  Image diff(actual.width, actual.height);
  std::size_t bad = 0;
  int worst = 0;
  for (int y = 0; y < actual.height; ++y)
    for (int x = 0; x < actual.width; ++x) {
      const auto* a = actual.pixel(x, y);
      const auto* r = ref.pixel(x, y);
      int d = 0;
      for (int c = 0; c < 4; ++c) d = std::max(d, std::abs(int(a[c]) - int(r[c])));
      worst = std::max(worst, d);
      auto* o = diff.pixel(x, y);
      bool is_bad = d > tol.max_channel_diff;
      bad += is_bad;
      // Differences in red over a faded copy of the reference.
      o[0] = is_bad ? 255 : std::uint8_t(r[0] / 4 + 160);
      o[1] = is_bad ? 0 : std::uint8_t(r[1] / 4 + 160);
      o[2] = is_bad ? 0 : std::uint8_t(r[2] / 4 + 160);
      o[3] = 255;
    }
  double fraction = double(bad) / (double(actual.width) * actual.height);
  if (fraction <= tol.max_bad_fraction) return {true, ""};
  io::write_png(out / (name + ".actual.png"), actual);
  io::write_png(out / (name + ".diff.png"), diff);
  return {false, std::to_string(bad) + " pixels (" + std::to_string(fraction * 100) + "%) differ by more than " +
                     std::to_string(tol.max_channel_diff) + " (worst " + std::to_string(worst) + "); see " +
                     (out / (name + ".diff.png")).string()};
}

}  // namespace tessera::test
