// libFuzzer target: the selection language. Compile the input; when it compiles, evaluate it on a
// small molecule with and without a periodic cell and check the result is sorted and in range.
#include <algorithm>

#include "fuzz_mol_common.hpp"

namespace {

const tessera::mol::Molecule& molecule() {
  static const tessera::mol::Molecule m = tessera::io::read_structure_text(
      "CRYST1   20.000   20.000   20.000  90.00  90.00  90.00 P 1           1\n"
      "ATOM      1  N   ALA A   1       1.000   1.000   1.000  1.00 10.00           N\n"
      "ATOM      2  CA  ALA A   1       2.400   1.100   1.000  1.00 12.00           C\n"
      "ATOM      3  C   ALA A   1       3.000   2.500   1.200  1.00 14.00           C\n"
      "ATOM      4  O   ALA A   1       2.300   3.500   1.300  1.00 16.00           O\n"
      "ATOM      5  CB  ALA A   1       2.900   0.200  -0.100  0.50 18.00           C\n"
      "HETATM    6  O   HOH B   2      19.500  19.000  18.000  1.00 30.00           O\n"
      "HETATM    7 NA    NA C   3      10.000  10.000  10.000  1.00 40.00          NA\n",
      tessera::io::StructureFormat::pdb, "fuzz.pdb");
  return m;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tessera;
  const mol::Molecule& m = molecule();
  try {
    const mol::Selection sel(std::string(reinterpret_cast<const char*>(data), size));
    mol::Box box;
    box.present = true;
    box.lengths = {20, 20, 20};
    const mol::Box* boxes[2] = {nullptr, &box};
    for (const mol::Box* b : boxes) {
      const auto idx = sel.evaluate(m, m.positions, b);
      if (!std::is_sorted(idx.begin(), idx.end()) || (!idx.empty() && idx.back() >= m.atom_count())) __builtin_trap();
    }
  } catch (const Error&) {
  }
  return 0;
}
