// libFuzzer target: the TRR trajectory reader (open, check every frame, read the readable ones).
#include "fuzz_mol_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  tessera::fuzz::trajectory(data, size, ".trr");
  return 0;
}
