// `tessera mol pathlines --cluster --pymol --paths` on TEM-1 in water, as a user runs it: the
// clustering, openings and both files are consistent with the visits, PyMOL loads the script,
// and bad options are refused with a message.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "run_command.hpp"
#include "test_paths.hpp"

using namespace tessera;
using nlohmann::json;

namespace {

const std::string kTop = test::shared_data("mol/traj/tem1/tem1_water.pqr").string();
const std::string kTraj = test::shared_data("mol/traj/tem1/tem1_water_40ps.xtc").string();
const std::string kSphere8 = "sphere 61.060005 61.140003 32.25 8";  // Ser70 OG at frame 0

test::CommandResult pathlines(const std::string& args) {
  return test::run_command(test::tessera_cmd() + " mol pathlines " + test::shell_quoted(kTop) + " " + test::shell_quoted(kTraj) +
                           " --roi " + test::shell_quoted(kSphere8) + " " + args);
}

json read_json(const std::filesystem::path& p) {
  std::ifstream in(p);
  return json::parse(in);
}

TEST(MolPathlinesCli, ClusterOpeningsPathsAndPymolAgreeOnTem1) {
  if (!std::filesystem::exists(kTraj)) GTEST_SKIP() << "no TEM-1 trajectory";
  const auto dir = test::case_dir("mol_pathlines_cli");
  const auto paths_file = dir / "paths.json", pymol_file = dir / "paths.py";
  const auto r = pathlines("--cluster --slow-speed 1.5 --json --paths " + test::shell_quoted(paths_file.string()) + " --pymol " +
                           test::shell_quoted(pymol_file.string()));
  ASSERT_EQ(r.rc, 0) << r.err;
  const json j = json::parse(r.out);
  for (const char* key : {"frames", "molecule_count", "path_count", "cluster_count", "entries", "exits", "mean_residence_ps", "seconds", "molecules"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["frames"], 200);
  EXPECT_EQ(j["path_count"], 147);  // = MDAnalysis (docs/pathlines.md, oracle)
  EXPECT_EQ(j["entries"], 132);
  EXPECT_EQ(j["exits"], 126);

  const std::size_t clusters = j["cluster_count"];
  EXPECT_GT(clusters, 0u);
  ASSERT_EQ(j["clusters"].size(), clusters);
  std::size_t slow = 0;
  for (const auto& c : j["clusters"]) slow += !c["helper"].get<bool>();
  EXPECT_GT(slow, 0u) << "waters rest near Ser70: slow clusters exist";
  std::size_t weights = 0;
  for (const auto& e : j["edges"]) {
    EXPECT_LT(e["from"].get<std::size_t>(), clusters);
    EXPECT_LT(e["to"].get<std::size_t>(), clusters);
    EXPECT_NE(e["from"], e["to"]);
    EXPECT_GE(e["weight"].get<std::size_t>(), 1u);
    weights += e["weight"].get<std::size_t>();
    EXPECT_EQ(e["bezier"][0], j["clusters"][e["from"].get<std::size_t>()]["centre"]) << "curves start at the cluster centre";
    for (int k = 1; k < 3; ++k) {  // inner control points near the 8 Å ROI (one ran off to 1,500 Å once)
      const auto& q = e["bezier"][k];
      const double dx = q[0].get<double>() - 61.06, dy = q[1].get<double>() - 61.14, dz = q[2].get<double>() - 32.25;
      EXPECT_LT(std::sqrt(dx * dx + dy * dy + dz * dz), 24.0) << e.dump();
    }
  }
  EXPECT_GT(j["edges"].size(), 0u);
  EXPECT_LE(weights, j["segment_count"].get<std::size_t>());
  EXPECT_EQ(weights + j["dropped_edges"].get<std::size_t>(), j["segment_count"].get<std::size_t>()) << "no edge dropped by default";

  const auto& openings = j["openings"];
  ASSERT_GT(openings.size(), 0u);
  std::size_t in = 0, out = 0, points = 0;
  for (const auto& o : openings) {
    in += o["in"].get<std::size_t>();
    out += o["out"].get<std::size_t>();
    points += o["points"].get<std::size_t>();
  }
  EXPECT_EQ(in, j["entries"].get<std::size_t>());
  EXPECT_EQ(out, j["exits"].get<std::size_t>());
  EXPECT_EQ(points, 2 * j["path_count"].get<std::size_t>());
  std::size_t visits = 0;
  std::vector<std::pair<std::size_t, std::size_t>> visit_openings;
  for (const auto& m : j["molecules"]) {
    ASSERT_EQ(m["visit_openings"].size(), m["visits"].size());
    for (const auto& vo : m["visit_openings"]) {
      EXPECT_LT(vo[0].get<std::size_t>(), openings.size());
      EXPECT_LT(vo[1].get<std::size_t>(), openings.size());
      visit_openings.emplace_back(vo[0], vo[1]);
    }
    visits += m["visits"].size();
  }
  EXPECT_EQ(visits, 147u);

  const json p = read_json(paths_file);
  ASSERT_EQ(p["paths"].size(), 147u);
  EXPECT_EQ(p["smooth_half_width"], 0) << "paths are written as recorded unless --smooth is given";
  std::size_t steps = 0;
  for (std::size_t k = 0; k < p["paths"].size(); ++k) {
    const auto& path = p["paths"][k];
    const std::size_t n = path["positions"].size();
    EXPECT_EQ(n, path["last_frame"].get<std::size_t>() - path["path_first_frame"].get<std::size_t>() + 1);
    EXPECT_EQ(path["entry_opening"].get<std::size_t>(), visit_openings[k].first);
    EXPECT_EQ(path["exit_opening"].get<std::size_t>(), visit_openings[k].second);
    steps += n - 1;
  }

  const auto py = test::run_command("/usr/bin/python3 " + test::shell_quoted(test::source_dir("tests/scripts/pymol_cgo_count.py").string()) +
                                    " " + test::shell_quoted(pymol_file.string()));
  if (py.rc == 3) GTEST_SKIP() << "pymol is not installed (Debian python3-pymol)";
  ASSERT_EQ(py.rc, 0) << py.err;
  const auto at = py.out.find("{\"names\"");
  ASSERT_NE(at, std::string::npos) << py.out;
  const json c = json::parse(py.out.substr(at));
  const auto& o = c["objects"];
  EXPECT_EQ(o["pathlines"]["CYLINDER"].get<std::size_t>(), steps);
  EXPECT_EQ(o["clusters"]["SPHERE"].get<std::size_t>(), clusters);
  EXPECT_EQ(o["edges"]["CYLINDER"].get<std::size_t>(), 16 * j["edges"].size());
  EXPECT_EQ(o["openings"]["SPHERE"].get<std::size_t>(), openings.size());
  std::size_t molecule_objects = 0;
  for (const auto& [name, counts] : o.items()) molecule_objects += name.rfind("pathline_", 0) == 0;
  EXPECT_EQ(molecule_objects, j["molecule_count"].get<std::size_t>());
}

TEST(MolPathlinesCli, SmoothAndDropSingleEdgesChangeTheOutput) {
  if (!std::filesystem::exists(kTraj)) GTEST_SKIP() << "no TEM-1 trajectory";
  const auto dir = test::case_dir("mol_pathlines_cli_smooth");
  const auto raw = pathlines("--json --paths " + test::shell_quoted((dir / "raw.json").string()));
  const auto smooth = pathlines("--smooth 3 --cluster --drop-single-edges true --json --paths " + test::shell_quoted((dir / "smooth.json").string()));
  ASSERT_EQ(raw.rc, 0) << raw.err;
  ASSERT_EQ(smooth.rc, 0) << smooth.err;
  EXPECT_EQ(json::parse(raw.out)["cluster_count"], 0) << "no clustering without --cluster";
  const json js = json::parse(smooth.out);
  for (const auto& e : js["edges"]) EXPECT_GE(e["weight"].get<int>(), 2);
  EXPECT_GT(js["dropped_edges"].get<int>(), 0);
  const json a = read_json(dir / "raw.json"), b = read_json(dir / "smooth.json");
  EXPECT_EQ(b["smooth_half_width"], 3);
  ASSERT_EQ(a["paths"].size(), b["paths"].size());
  int moved = 0, smoothable = 0;
  for (std::size_t k = 0; k < a["paths"].size(); ++k) {
    const auto& pa = a["paths"][k]["positions"];
    const auto& pb = b["paths"][k]["positions"];
    ASSERT_EQ(pa.size(), pb.size());
    EXPECT_EQ(pa.front(), pb.front()) << "smoothing keeps the ends";
    EXPECT_EQ(pa.back(), pb.back());
    if (pa.size() < 3) {
      EXPECT_EQ(pa, pb) << "two points have no inner point to smooth";
      continue;
    }
    ++smoothable;
    moved += pa != pb;
  }
  EXPECT_GT(smoothable, 50);
  EXPECT_EQ(moved, smoothable);
}

TEST(MolPathlinesCli, BadClusterOptionsAreRefusedWithAMessage) {
  struct Case { std::string args, says; int rc; };
  const Case cases[] = {
      {"--cluster --coverage 0", "--coverage", 2},
      {"--cluster --slow-speed -1", "--slow-speed", 2},
      {"--opening-distance -1", "--merge-distance", 2},
      {"--cluster --pymol /nonexistent-dir/x.py", "/nonexistent-dir", 1},
      {"--paths /nonexistent-dir/p.json", "/nonexistent-dir", 1},
  };
  for (const Case& c : cases) {
    const auto r = pathlines(c.args);
    EXPECT_EQ(r.rc, c.rc) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.args << "\n" << r.err;
  }
}

}  // namespace
