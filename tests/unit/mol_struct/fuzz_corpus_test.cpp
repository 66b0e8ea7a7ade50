// Replays the fuzz corpora of the structure readers and the selection language
// (tests/fuzz/corpus/mol_*/ and sel/) through the normal build: every input reads or fails with a
// tessera::Error naming the input; no other exception, no non-finite coordinate.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "tessera/core/status.hpp"
#include "tessera/io/mol/structure.hpp"
#include "tessera/mol/selection/selection.hpp"
#include "test_paths.hpp"

using namespace tessera;

namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream is(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(is), {}};
}

std::vector<std::filesystem::path> corpus(const std::string& name) {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::directory_iterator(test::source_dir("tests/fuzz/corpus/" + name)))
    if (e.is_regular_file()) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(FuzzCorpus, StructureInputsReadOrFailWithALocatedError) {
  for (const auto& [dir, fmt] : {std::pair{"mol_pdb", io::StructureFormat::pdb}, std::pair{"mol_cif", io::StructureFormat::mmcif},
                                 std::pair{"mol_pqr", io::StructureFormat::pqr}, std::pair{"mol_gro", io::StructureFormat::gro},
                                 std::pair{"mol_psf", io::StructureFormat::psf}}) {
    const auto files = corpus(dir);
    EXPECT_FALSE(files.empty()) << dir;
    for (const auto& f : files) {
      SCOPED_TRACE(f.string());
      const std::string name = f.filename().string();
      for (bool drop : {false, true}) {
        try {
          io::StructureReadParams p;
          p.drop_nonfinite = drop;
          const mol::Molecule m = io::read_structure_text(slurp(f), fmt, name, p);
          for (const auto& x : m.positions) EXPECT_TRUE(std::isfinite(x.x + x.y + x.z));
        } catch (const Error& e) {
          EXPECT_EQ(std::string(e.what()).rfind(name, 0), 0u) << e.what();  // names the input first
          for (const char* t : {"_M_", "bad_alloc", "vector::", "basic_string", "std::"})
            EXPECT_EQ(std::string(e.what()).find(t), std::string::npos) << "library text: " << e.what();
        } catch (const std::exception& e) {
          ADD_FAILURE() << "foreign exception: " << e.what();
        }
      }
    }
  }
}

TEST(FuzzCorpus, SelectionInputsCompileOrFailWithAColumn) {
  const mol::Molecule m = io::read_structure(test::shared_data("mol/pdb/1crn.pdb"), {false, false});
  const auto files = corpus("sel");
  EXPECT_FALSE(files.empty());
  for (const auto& f : files) {
    SCOPED_TRACE(f.string());
    try {
      const mol::Selection sel(slurp(f));
      const auto idx = sel.evaluate(m);
      EXPECT_TRUE(std::is_sorted(idx.begin(), idx.end()));
    } catch (const ParseError& e) {
      EXPECT_EQ(e.where().file, "selection");
      EXPECT_GT(e.where().column, 0) << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << "foreign exception: " << e.what();
    }
  }
}

}  // namespace
