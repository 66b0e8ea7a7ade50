// libFuzzer target: the PLY reader (fuzz_mesh.hpp).
#include "fuzz_mesh.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fuzz_mesh(data, size, tessera::io::FeFormat::ply, "fuzz.ply");
}
