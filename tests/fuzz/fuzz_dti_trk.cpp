// libFuzzer target: the TrackVis .trk reader (header, byte order, voxel order, every track).
#include "fuzz_dti_common.hpp"
#include "tessera/io/dti/trk.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  tessera::fuzz::dti_file(data, size, ".trk", [](const std::filesystem::path& p) {
    const auto t = tessera::io::dti::read_trk(p);
    if (t.offsets.back() != t.points.size()) __builtin_trap();
    for (const auto& q : t.points)
      if (!q.allFinite()) __builtin_trap();
  });
  return 0;
}
