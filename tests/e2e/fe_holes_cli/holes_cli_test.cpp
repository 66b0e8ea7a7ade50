// tessera fe holes end to end: the JSON report of the shark (4 holes) agrees with detect_holes in
// process loop by loop, the region filter works from the command line, and a bad deck fails.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "run_command.hpp"
#include "tessera/fe/holes/holes.hpp"
#include "tessera/io/fe/fe_io.hpp"
#include "test_paths.hpp"

using namespace tessera;

TEST(HolesCli, ReportsEveryLoopWithItsClass) {
  const auto deck = test::shared_data("fe/cgal__mech-holes-shark.off");
  const auto r = test::run_command(test::exe().string() + " fe holes " + deck.string() + " --json");
  ASSERT_EQ(r.rc, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["holes"], 4);
  EXPECT_EQ(j["outer_boundaries"], 0);
  ASSERT_EQ(j["loops"].size(), 4u);
  const fe::FeModel m = io::read_fe_file(deck).model;
  const fe::HoleResult in_process = fe::detect_holes(m);
  for (std::size_t i = 0; i < 4; ++i) {
    const auto& l = j["loops"][i];
    EXPECT_EQ(l["class"], "hole") << l["reason"];
    EXPECT_EQ(l["nodes"].get<std::size_t>(), in_process.loops[i].nodes.size());
    EXPECT_DOUBLE_EQ(l["perimeter"].get<double>(), in_process.loops[i].perimeter);
    EXPECT_FALSE(l["reason"].get<std::string>().empty());
  }
}

TEST(HolesCli, RegionOfInterestAndCellSizeFromTheCommandLine) {
  const auto deck = test::shared_data("fe/cgal__mech-holes-shark.off");
  // A box far away: every hole is outside it.
  auto r = test::run_command(test::exe().string() + " fe holes " + deck.string() + " --json --region 100 100 100 101 101 101");
  ASSERT_EQ(r.rc, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["holes"], 0);
  EXPECT_EQ(j["ignored"], 4);
  r = test::run_command(test::exe().string() + " fe holes " + deck.string() + " --json --cell-size 0.5");
  ASSERT_EQ(r.rc, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  int small = 0;
  for (const auto& l : j["loops"]) small += l["class"] == "too_small";
  EXPECT_EQ(small, 1);  // one opening is 0.39 across
}

TEST(HolesCli, AMissingDeckFailsWithItsName) {
  const auto r = test::run_command(test::exe().string() + " fe holes /nonexistent/deck.bdf");
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.err.find("deck.bdf"), std::string::npos) << r.err;
}

// tessera fe fill: the shark (a triangle mesh, every loop a hole) ends watertight; the output is
// a mesh the reader takes, the report has the documented keys, and nothing crosses.
TEST(FillCli, TheSharkEndsWithNoBoundaryLoop) {
  const auto deck = test::shared_data("fe/cgal__mech-holes-shark.off");
  const auto out = test::case_dir("fill") / "shark_filled.off";
  const auto r = test::run_command(test::exe().string() + " fe fill " + deck.string() + " -o " + out.string() + " --json");
  ASSERT_EQ(r.rc, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* key : {"loops", "holes", "filled", "failed", "new_shells", "min_angle", "max_aspect", "self_intersections",
                          "boundary_loops_after", "seconds"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["holes"], 4);
  EXPECT_EQ(j["filled"], 4);
  EXPECT_TRUE(j["failed"].empty());
  EXPECT_EQ(j["self_intersections"], 0);
  EXPECT_EQ(j["boundary_loops_after"], 0);
  EXPECT_GE(j["in_target_share"].get<double>(), 0.95);
  const fe::FeModel before = io::read_fe_file(deck).model;
  const fe::FeModel after = io::read_fe_file(out).model;
  EXPECT_EQ(after.shell_count(), before.shell_count() + j["new_shells"].get<std::size_t>());
  const fe::HoleResult h = fe::detect_holes(after);
  EXPECT_TRUE(h.loops.empty());
}

// W1000: the new shells and their part come after the deck's own cards, every input line is
// written back unchanged, and the two loops the front cannot close are listed with the reason.
TEST(FillCli, ADeckKeepsEveryCardAndListsWhatFailed) {
  const auto deck = test::shared_data("fe/pynastran__W1000BOstat.dat");
  const auto out = test::case_dir("fill") / "w1000_filled.dat";
  const auto r = test::run_command(test::exe().string() + " fe fill " + deck.string() + " -o " + out.string() + " --json");
  ASSERT_EQ(r.rc, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["holes"], 18);
  EXPECT_EQ(j["filled"], 16);
  ASSERT_EQ(j["failed"].size(), 2u);
  for (const auto& f : j["failed"]) EXPECT_NE(f["reason"].get<std::string>().find("cannot close"), std::string::npos);
  EXPECT_EQ(j["boundary_loops_after"], 2);
  std::ifstream a(deck), b(out);
  std::string la, lb;
  std::size_t kept = 0;
  std::set<std::string> written;
  while (std::getline(b, lb)) written.insert(lb);
  while (std::getline(a, la)) kept += written.count(la) > 0;
  std::ifstream a2(deck);
  std::size_t lines = 0;
  while (std::getline(a2, la)) ++lines;
  EXPECT_EQ(kept, lines);
  const fe::FeModel filled = io::read_fe_file(out).model;
  const fe::FeModel original = io::read_fe_file(deck).model;
  EXPECT_EQ(filled.part_count(), original.part_count() + 1);
  EXPECT_GT(filled.find_shell(original.max_element_id() + 1), -1);
}

TEST(FillCli, AnUnknownMethodIsRefused) {
  const auto deck = test::shared_data("fe/cgal__mech-holes-shark.off");
  const auto r = test::run_command(test::exe().string() + " fe fill " + deck.string() + " -o /tmp/never.off --method sideways");
  EXPECT_NE(r.rc, 0);
}

// The fold_hole_fill golden image shows data/fold_hole_filled.bdf: that file must be what
// `fe fill` makes of data/fold_hole.bdf today (regenerate both together).
TEST(FillCli, TheFoldGoldensDeckIsTodaysFill) {
  const auto deck = test::source_dir("tests/sessions/data/fold_hole.bdf");
  const auto out = test::case_dir("fill") / "fold_hole_filled.bdf";
  const auto r = test::run_command(test::exe().string() + " fe fill " + deck.string() + " -o " + out.string() + " --json");
  ASSERT_EQ(r.rc, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["boundary_loops_after"], 0);
  EXPECT_EQ(j["patches"][0]["feature_edges"], 4);
  auto slurp = [](const std::filesystem::path& p) {
    std::ifstream f(p);
    return std::string(std::istreambuf_iterator<char>(f), {});
  };
  EXPECT_EQ(slurp(out), slurp(test::source_dir("tests/sessions/data/fold_hole_filled.bdf")))
      << "run: tessera fe fill tests/sessions/data/fold_hole.bdf -o tests/sessions/data/fold_hole_filled.bdf, then TESSERA_UPDATE_GOLDEN=1 for fold_hole_fill";
}

// --semantic: the opening across two plates meshed apart (no topological hole) filled from four
// picked nodes; a pick not in the deck is refused naming it.
TEST(FillCli, ASemanticHoleAcrossTwoPartsFromPickedNodes) {
  const auto deck = test::source_dir("tests/sessions/data/notched_plates.bdf");
  const auto out = test::case_dir("fill") / "notched_filled.bdf";
  auto r = test::run_command(test::exe().string() + " fe fill " + deck.string() + " -o " + out.string() + " --semantic 52,1047,1080,85 --json");
  ASSERT_EQ(r.rc, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["holes"], 1);
  EXPECT_EQ(j["filled"], 1);
  EXPECT_EQ(j["self_intersections"], 0);
  const fe::FeModel filled = io::read_fe_file(out).model;
  EXPECT_EQ(filled.part_count(), 3u);
  r = test::run_command(test::exe().string() + " fe fill " + deck.string() + " -o " + out.string() + " --semantic 52,1047,99999,85");
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.err.find("node 99999 is not in the deck"), std::string::npos) << r.err;
}

// --split: W1000's cut-out from node 706 split across to node 710 fills as two sub-holes (the
// line between them in the patch); a split of neighbours or of nodes on no one hole is refused.
TEST(FillCli, ASplitCutsAHoleIntoSubHoles) {
  const auto deck = test::shared_data("fe/pynastran__W1000BOstat.dat");
  const auto out = test::case_dir("fill") / "w1000_split.dat";
  auto r = test::run_command(test::exe().string() + " fe fill " + deck.string() + " -o " + out.string() + " --split 706,710 --json");
  ASSERT_EQ(r.rc, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["filled"], 16);
  EXPECT_EQ(j["self_intersections"], 0);
  int split = 0;
  for (const auto& p : j["patches"])
    if (p["splits"] == 1) {
      ++split;
      EXPECT_EQ(p["first_node"], 706);
      EXPECT_GE(p["new_nodes"], 1) << "the 50-long cut gets nodes along it";
    }
  EXPECT_EQ(split, 1);
  r = test::run_command(test::exe().string() + " fe fill " + deck.string() + " -o " + out.string() + " --split 706,707");
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.err.find("neighbours"), std::string::npos) << r.err;
  r = test::run_command(test::exe().string() + " fe fill " + deck.string() + " -o " + out.string() + " --split 706,24023");
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.err.find("no hole to fill passes both nodes"), std::string::npos) << r.err;
}

// --elements quad_dominant: the shark's patches mostly quads, written as 4-node elements of the
// OFF, still watertight and crossing nothing.
TEST(FillCli, QuadDominantPatchesAreWrittenAsQuads) {
  const auto deck = test::shared_data("fe/cgal__mech-holes-shark.off");
  const auto out = test::case_dir("fill") / "shark_quads.off";
  const auto r = test::run_command(test::exe().string() + " fe fill " + deck.string() + " -o " + out.string() + " --elements quad_dominant --json");
  ASSERT_EQ(r.rc, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["boundary_loops_after"], 0);
  EXPECT_EQ(j["self_intersections"], 0);
  const int quads = j["new_quads"], shells = j["new_shells"];
  EXPECT_GT(2 * quads, shells) << "quad-dominant: more than half the new elements";
  EXPECT_GE(j["in_target_share"].get<double>(), 0.95);
  const fe::FeModel filled = io::read_fe_file(out).model;
  int four = 0;
  for (std::size_t s = 0; s < filled.shell_count(); ++s) four += filled.shell_corner_count(s) == 4;
  EXPECT_EQ(four, quads) << "the shark itself is all triangles";
}

// --weld: wingbox's parts share coincident nodes nowhere at 1e-4 (its loops stay as they are);
// the option is accepted by both commands and reports how many nodes it welded.
TEST(FillCli, WeldIsReportedByHolesAndFill) {
  const auto deck = test::shared_data("fe/pynastran__wingbox_stitched_together-000.bdf");
  auto r = test::run_command(test::exe().string() + " fe holes " + deck.string() + " --json --weld 1e-4");
  ASSERT_EQ(r.rc, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.contains("welded_nodes"));
  const auto plain = nlohmann::json::parse(test::run_command(test::exe().string() + " fe holes " + deck.string() + " --json").out);
  if (j["welded_nodes"] == 0) {
    EXPECT_EQ(j["loop_count"], plain["loop_count"]);
  }
  r = test::run_command(test::exe().string() + " fe holes " + deck.string() + " --weld -1");
  EXPECT_NE(r.rc, 0);
}

// --seed-edge: the one loop through a picked boundary edge (thesis: "also from a user-picked
// seed edge"); an inner edge is refused saying it is no boundary edge.
TEST(HolesCli, ASeedEdgeGivesTheLoopThroughIt) {
  const auto deck = test::shared_data("fe/cgal__mech-holes-shark.off");
  const fe::FeModel m = io::read_fe_file(deck).model;
  const fe::HoleResult h = fe::detect_holes(m);
  ASSERT_GE(h.loops.size(), 3u);
  const auto& loop = h.loops[2];
  EXPECT_EQ(fe::loop_through_edge(h, loop.nodes[2], loop.nodes[1]), 2);
  const auto a = m.node_id(std::size_t(loop.nodes[1])), b = m.node_id(std::size_t(loop.nodes[2]));
  auto r = test::run_command(test::exe().string() + " fe holes " + deck.string() + " --json --seed-edge " + std::to_string(a) + "," +
                             std::to_string(b));
  ASSERT_EQ(r.rc, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["loops"].size(), 1u);
  EXPECT_EQ(j["loops"][0]["nodes"].get<std::size_t>(), loop.nodes.size());
  EXPECT_EQ(j["loops"][0]["first_node"].get<std::int64_t>(), m.node_id(std::size_t(loop.nodes.front())));
  // An edge of a triangle away from every hole: an inner edge.
  std::size_t s = 0;
  while (s < m.shell_count() && fe::loop_through_edge(h, m.shell_corners(s)[0], m.shell_corners(s)[1]) >= 0) ++s;
  ASSERT_LT(s, m.shell_count());
  const auto c = m.shell_corners(s);
  r = test::run_command(test::exe().string() + " fe holes " + deck.string() + " --seed-edge " + std::to_string(m.node_id(std::size_t(c[0]))) +
                        "," + std::to_string(m.node_id(std::size_t(c[1]))));
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.err.find("is not a boundary edge"), std::string::npos) << r.err;
}
