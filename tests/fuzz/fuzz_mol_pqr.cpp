// libFuzzer target: the PQR structure reader (read_structure_text, with and without drop_nonfinite).
#include "fuzz_mol_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  tessera::fuzz::structure(data, size, tessera::io::StructureFormat::pqr);
  return 0;
}
