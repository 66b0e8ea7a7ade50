// Per-residue DSSP codes against the reference DSSP program (mkdssp 4.2.2, Debian package dssp),
// whose output is stored in data/*.dssp.txt (regenerate: mkdssp --output-format dssp IN.pdb OUT).
// We do not compute bends (S) or polyproline (P): both count as blank.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>
#include <tuple>

#include "tessera/io/mol/structure.hpp"
#include "tessera/mol/structure/secondary_structure.hpp"
#include "test_paths.hpp"

using namespace tessera;

namespace {

struct Agreement {
  std::size_t compared = 0, exact = 0, three_state = 0;
};

char three(char c) {
  if (c == 'H' || c == 'G' || c == 'I') return 'H';
  if (c == 'E' || c == 'B') return 'E';
  return '-';
}

Agreement compare(const std::string& pdb, const std::string& ref) {
  auto m = io::read_structure(test::shared_data(pdb));
  auto r = mol::compute_dssp(m);
  std::map<std::tuple<std::string, int, char>, std::size_t> index;
  for (std::size_t i = 0; i < m.residue_count(); ++i) {
    const auto& res = m.residues[i];
    if (m.classification[res.first_atom] == mol::AtomClass::protein)
      index[{m.chains[res.chain].name, res.resid, res.insertion_code}] = i;
  }
  std::ifstream in(test::source_dir("tests/unit/mol_struct/data/" + ref));
  EXPECT_TRUE(in.good()) << ref;
  Agreement a;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    std::string chain, icode, code;
    int resid = 0;
    ss >> chain >> resid >> icode >> code;
    auto it = index.find({chain, resid, icode == "-" ? ' ' : icode[0]});
    if (it == index.end()) { ADD_FAILURE() << "no residue " << line; continue; }
    char want = code[0] == 'S' || code[0] == 'P' ? '-' : code[0];
    char got = r.dssp_code[it->second] == ' ' ? '-' : r.dssp_code[it->second];
    ++a.compared;
    a.exact += want == got;
    a.three_state += three(want) == three(got);
  }
  return a;
}

}  // namespace

TEST(DsspReference, Crambin_MatchesMkdsspExactly) {
  Agreement a = compare("mol/pdb/1crn.pdb", "1crn.dssp.txt");
  EXPECT_EQ(a.compared, 46u);
  EXPECT_EQ(a.exact, 46u);
}

TEST(DsspReference, GroEL_AgreesWithMkdssp) {
  Agreement a = compare("mol/pdb/1aon.pdb.gz", "1aon.dssp.txt");
  EXPECT_EQ(a.compared, 8015u);
  const double exact = double(a.exact) / a.compared, three_state = double(a.three_state) / a.compared;
  std::printf("1aon vs mkdssp: %zu residues, 8-state %.2f%%, 3-state %.2f%%\n", a.compared, 100 * exact, 100 * three_state);
  EXPECT_GE(exact, 0.999);  // 100.00% measured (8,015 of 8,015)
  EXPECT_GE(three_state, 0.999);
}
