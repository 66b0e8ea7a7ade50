// Mutation campaign over real structure files (docs/reliability.md): every damaged copy either
// reads to the unchanged result, reads to a changed but valid molecule (a deleted ATOM line is a
// smaller molecule), or throws tessera::Error naming the file and the line; never a crash, a
// foreign exception or a non-finite coordinate.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include "file_text.hpp"

#include "mutations.hpp"
#include "tessera/core/status.hpp"
#include "tessera/io/mol/structure.hpp"
#include "test_paths.hpp"

using namespace tessera;

namespace {

using tessera::test::slurp;

// The first `atoms` atom lines of a real file (whole records), to keep the campaign fast.
std::string head_lines(const std::string& text, std::size_t lines) {
  std::size_t at = 0;
  for (std::size_t k = 0; k < lines && at != std::string::npos; ++k) at = text.find('\n', at + 1);
  return at == std::string::npos ? text : text.substr(0, at + 1);
}

std::string gro_head(const std::string& gro, int atoms) {
  std::string out = gro.substr(0, gro.find('\n') + 1) + std::to_string(atoms) + "\n";
  std::size_t at = gro.find('\n', gro.find('\n') + 1) + 1;
  for (int k = 0; k < atoms; ++k) {
    const std::size_t e = gro.find('\n', at);
    out += gro.substr(at, e - at + 1);
    at = e + 1;
  }
  const std::size_t last = gro.rfind('\n', gro.size() - 2);
  return out + gro.substr(last + 1);
}

bool same(const mol::Molecule& a, const mol::Molecule& b) {
  return a.atom_count() == b.atom_count() && a.positions == b.positions && a.name == b.name &&
         a.residue_count() == b.residue_count() && a.bonds.size() == b.bonds.size();
}

TEST(StructureMutation, EveryDamagedCopyIsALocatedErrorOrAValidMolecule) {
  struct Source { const char* name; std::string text; };
  const std::string crn = slurp(test::shared_data("mol/pdb/1crn.pdb"));
  const std::vector<Source> sources = {
      {"1crn.pdb", crn},
      {"1crn.cif", slurp(test::shared_data("mol/pdb/1CRN.cif"))},
      {"adk_oplsaa.pqr", head_lines(slurp(test::shared_data("mol/traj/adk_oplsaa.pqr")), 400)},
      {"md.gro", gro_head(slurp(test::shared_data("mol/traj/md.gro")), 300)},
      {"adk.psf", slurp(test::shared_data("mol/traj/adk.psf"))},
  };
  io::StructureReadParams params;
  params.detect_bonds = false;
  params.compute_secondary = false;
  test::Tally tally;
  int seed = 1;
  for (const Source& s : sources) {
    const auto fmt = io::structure_format_from_path(s.name);
    const mol::Molecule intact = io::read_structure_text(s.text, fmt, s.name, params);
    for (const test::Mutation& m : test::mutations(s.text, true, fmt == io::StructureFormat::psf ? 4 : 8, seed++)) {
      test::Outcome o;
      std::string why;
      try {
        const mol::Molecule got = io::read_structure_text(m.bytes, fmt, s.name, params);
        bool finite = true;
        for (const auto& p : got.positions) finite = finite && std::isfinite(p.x + p.y + p.z);
        o = !finite ? test::Outcome::crash : same(got, intact) ? test::Outcome::unchanged : test::Outcome::changed_valid;
        if (!finite) why = "non-finite coordinate accepted";
      } catch (const Error& e) {
        why = e.what();
        o = test::library_text(why)        ? test::Outcome::crash
            : test::located(why, s.name) ? test::Outcome::located_error
            : why.rfind(std::string(s.name) + ": ", 0) == 0 ? test::Outcome::file_error
                                                               : test::Outcome::unlocated_error;
      } catch (const std::exception& e) {
        why = std::string("foreign exception: ") + e.what();
        o = test::Outcome::crash;
      }
      tally.add(s.name, o);
      EXPECT_NE(o, test::Outcome::unlocated_error) << s.name << " " << m.kind << ": " << why;
      EXPECT_NE(o, test::Outcome::crash) << s.name << " " << m.kind << ": " << why;
    }
  }
  std::printf("structure mutation campaign (seeded):\n%s", tally.table().c_str());
}

}  // namespace
