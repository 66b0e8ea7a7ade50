// tessera fe relax / relax-local end to end: the deck written back holds every untouched card
// byte for byte, and exactly the reported nodes at the positions relax() gives in process.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "run_command.hpp"
#include "tessera/fe/relax/relax.hpp"
#include "tessera/io/fe/fe_io.hpp"
#include "test_paths.hpp"

using namespace tessera;

namespace {

std::vector<std::string> lines_of(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

}  // namespace

TEST(RelaxCli, WritesOnlyTheMovedGridsAndReportsThem) {
  const auto deck = test::shared_data("fe/pynastran__W1000BOstat.dat");
  const auto out = test::case_dir("relax_cli") / "relaxed.dat";
  const auto r = test::run_command(test::exe().string() + " fe relax " + deck.string() + " --part 1 --json -o " + out.string());
  ASSERT_EQ(r.rc, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* key : {"seconds", "nodes_moved", "max_displacement", "max_surface_distance", "failing_before", "failing_after"})
    EXPECT_TRUE(j.contains(key)) << key;
  const long long moved = j["nodes_moved"];
  ASSERT_GT(moved, 100);
  EXPECT_LE(j["failing_after"]["aspect"].get<int>(), j["failing_before"]["aspect"].get<int>());
  // Per part: every element is in one part, so the parts listed (those failing before or after)
  // add up to the model's counts. (Neighbours of part 1 change too: its border nodes slide.)
  ASSERT_TRUE(j["per_part"].is_array());
  long long sum_before = 0, sum_after = 0;
  for (const auto& part : j["per_part"]) {
    sum_before += part["hard_failing_elements_before"].get<long long>();
    sum_after += part["hard_failing_elements_after"].get<long long>();
  }
  EXPECT_EQ(sum_before, j["hard_failing_elements_before"].get<long long>());
  EXPECT_EQ(sum_after, j["hard_failing_elements_after"].get<long long>());
  EXPECT_LT(sum_after, sum_before);

  // In process, the same relaxation.
  const fe::FeModel before = io::read_fe_file(deck).model;
  const std::vector<std::int32_t> shells = before.part_shells(before.find_part(1));
  fe::RelaxParams p;
  p.only_shells = shells;
  const fe::RelaxResult expect = fe::relax(before, p);
  ASSERT_EQ(expect.nodes_moved_count, moved);

  const fe::FeModel after = io::read_fe_file(out).model;
  ASSERT_EQ(after.node_count(), before.node_count());
  ASSERT_EQ(after.shell_count(), before.shell_count());
  std::map<std::int64_t, glm::dvec3> want;
  for (std::size_t k = 0; k < expect.nodes.size(); ++k) want[before.node_id(std::size_t(expect.nodes[k]))] = expect.positions[k];
  long long differing = 0;
  for (std::size_t v = 0; v < before.node_count(); ++v) {
    const std::int32_t w = after.find_node(before.node_id(v));
    ASSERT_GE(w, 0);
    const glm::dvec3 a = after.node_position(std::size_t(w));
    auto it = want.find(before.node_id(v));
    if (it == want.end()) {
      EXPECT_EQ(a, before.node_position(v)) << before.node_id(v);
      continue;
    }
    ++differing;
    EXPECT_LT(glm::length(a - it->second), 1e-6 * glm::length(it->second)) << before.node_id(v);  // large-field precision
  }
  EXPECT_EQ(differing, moved);

  // Byte for byte: every input line not a GRID of a moved node is in the output.
  std::multiset<std::string> written;
  for (auto& l : lines_of(out)) written.insert(l);
  long long missing = 0;
  for (const auto& l : lines_of(deck)) {
    auto it = written.find(l);
    if (it != written.end()) {
      written.erase(it);
      continue;
    }
    ++missing;
    ASSERT_EQ(l.rfind("GRID", 0), 0u) << "changed: " << l;
    const std::int64_t id = std::stoll(l.substr(8, 8));
    EXPECT_TRUE(want.count(id)) << "GRID " << id << " rewritten but not moved";
  }
  EXPECT_EQ(missing, moved);
}

TEST(RelaxCli, LocalRelaxAndBadArgumentsGiveClearErrors) {
  const auto deck = test::shared_data("fe/pynastran__a101x.dat");
  const auto out = test::case_dir("relax_cli") / "local.dat";
  auto r = test::run_command(test::exe().string() + " fe relax-local " + deck.string() + " --node 10404 --json -o " + out.string());
  ASSERT_EQ(r.rc, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_GT(j["nodes_moved"].get<int>(), 0);
  EXPECT_LT(j["failing_after"]["aspect"].get<int>(), j["failing_before"]["aspect"].get<int>());
  r = test::run_command(test::exe().string() + " fe relax-local " + deck.string() + " --node 99999999 -o " + out.string());
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("node 99999999 is not in the deck"), std::string::npos) << r.err;
  const auto ids = test::case_dir("relax_cli") / "ids.txt";
  std::ofstream(ids) << "10404, 10405\n12x\n";
  r = test::run_command(test::exe().string() + " fe relax " + deck.string() + " --nodes " + ids.string() + " -o " + out.string());
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("ids.txt:2:1"), std::string::npos) << r.err;
  r = test::run_command(test::exe().string() + " fe relax " + deck.string() + " --damping -1 -o " + out.string());
  EXPECT_NE(r.rc, 0);
}
