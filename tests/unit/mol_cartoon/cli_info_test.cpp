// `tessera mol info --json` reports the residue counts the cartoon draws: helix, sheet, coil.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "run_command.hpp"
#include "test_paths.hpp"

using namespace tessera;

TEST(CartoonCli, MolInfoJson_HelixSheetCoil) {
  const auto r = test::run_command(test::tessera_cmd() + " mol info '" + test::shared_data("mol/pdb/1crn.pdb").string() + "' --json");
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.contains("helix") && j.contains("sheet") && j.contains("coil")) << r.out;
  const auto& ss = j["secondary_structure"];
  EXPECT_EQ(j["helix"], ss["helix"]);
  EXPECT_EQ(j["sheet"], ss["strand"]);
  EXPECT_EQ(ss["sheet"], ss["strand"]);  // the old keys stay
  EXPECT_EQ(j["coil"].get<int>(), ss["coil"].get<int>() + ss["turn"].get<int>());
  EXPECT_EQ(j["helix"].get<int>() + j["sheet"].get<int>() + j["coil"].get<int>(), 46);  // every protein residue
  EXPECT_GT(j["helix"].get<int>(), 0);
  EXPECT_GT(j["sheet"].get<int>(), 0);
}
