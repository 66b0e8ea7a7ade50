// End to end: `tessera fe check` prints the report and gates on hard limits with exit 3.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "tessera/io/atomic_file.hpp"
#include "tessera/io/fe/fe_io.hpp"
#include "test_paths.hpp"
#include "vtk_oracle.hpp"

namespace {

struct CliRun {
  int rc = -1;
  std::string out;
};

CliRun run(const std::string& args) {
  CliRun r;
  const std::string cmd = tessera::test::exe().string() + " fe check " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int st = pclose(p);
  r.rc = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

std::string deck(const char* name) { return tessera::test::shared_data(std::string("fe/") + name).string(); }

}  // namespace

TEST(FeCheckCli, JsonHasModelTopologyAndQualityKeys) {
  const CliRun r = run(deck("pynastran__W1000BOstat.dat") + " --json");
  ASSERT_EQ(r.rc, 3) << r.out;  // 866 elements below the thesis aspect ratio 0.5
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["shells"], 5740);
  EXPECT_EQ(j["quads"], 5641);
  EXPECT_EQ(j["trias"], 99);
  EXPECT_EQ(j["parts"], 14);
  EXPECT_EQ(j["components"], 12);       // README topology table
  EXPECT_EQ(j["boundary_loops"], 28);
  EXPECT_EQ(j["nonmanifold_edges"], 99);
  EXPECT_TRUE(j["nodes"].is_number());
  EXPECT_EQ(j["per_part"].size(), 14u);
}

namespace {

// Oracle values per element: VTK's vtkMeshQuality (Verdict) and the numpy diagonal/median ratio of
// vtk_oracle.py, in the JSON's metric names; NaN where a metric does not apply (skew, taper of
// triangles). Triangles have no warping (0, docs/quality.md).
struct OracleMetrics {
  std::vector<std::array<double, 9>> values;  // distortion aspect edge_ratio min_angle max_angle warping skew taper scaled_jacobian
  std::vector<std::int64_t> ids;
};

OracleMetrics vtk_metrics_of(const std::string& deck_path) {
  const tessera::fe::FeModel m = tessera::io::read_fe_model(deck_path);
  std::vector<std::array<glm::dvec3, 4>> quads;
  std::vector<std::array<glm::dvec3, 3>> trias;
  std::vector<std::int64_t> quad_ids, tria_ids;
  for (std::size_t s = 0; s < m.shell_count(); ++s) {
    const auto c = m.shell_corners(s);
    if (m.shell_corner_count(s) == 4) {
      quads.push_back({m.node_position(std::size_t(c[0])), m.node_position(std::size_t(c[1])), m.node_position(std::size_t(c[2])), m.node_position(std::size_t(c[3]))});
      quad_ids.push_back(m.shell_id(s));
    } else {
      trias.push_back({m.node_position(std::size_t(c[0])), m.node_position(std::size_t(c[1])), m.node_position(std::size_t(c[2]))});
      tria_ids.push_back(m.shell_id(s));
    }
  }
  std::vector<tessera::test::VtkQuad> vq;
  std::vector<tessera::test::VtkTria> vt;
  tessera::test::run_vtk_oracle(quads, trias, "cli_check_w1000", vq, vt);
  OracleMetrics o;
  const double nan = std::nan("");
  for (std::size_t i = 0; i < vq.size(); ++i) {
    const auto& v = vq[i];
    const double warp = std::acos(std::clamp(std::cbrt(v.warpage), -1.0, 1.0)) * 180.0 / M_PI;
    o.values.push_back({v.diagonal_ratio, 1.0 / v.edge_ratio, v.edge_ratio, v.min_angle, v.max_angle, warp, v.skew, v.taper, v.scaled_jacobian});
    o.ids.push_back(quad_ids[i]);
  }
  for (std::size_t i = 0; i < vt.size(); ++i) {
    const auto& v = vt[i];
    o.values.push_back({v.median_ratio, 1.0 / v.edge_ratio, v.edge_ratio, v.min_angle, v.max_angle, 0.0, nan, nan, v.scaled_jacobian});
    o.ids.push_back(tria_ids[i]);
  }
  return o;
}

}  // namespace

TEST(FeCheckCli, WorstValuesAndFailingCountsMatchVtk) {
  const CliRun r = run(deck("pynastran__W1000BOstat.dat") + " --json");
  ASSERT_EQ(r.rc, 3) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const OracleMetrics o = vtk_metrics_of(deck("pynastran__W1000BOstat.dat"));
  ASSERT_EQ(o.values.size(), 5740u);
  // Thesis profile, hard bounds of docs/quality.md (the limits themselves pass); +1: larger is worse.
  struct Criterion {
    const char* name;
    int worse;
    double hard;  // NaN: no hard bound
  };
  const double none = std::nan("");
  const Criterion crit[9] = {{"distortion", -1, 0.4}, {"aspect", -1, 0.5},   {"edge_ratio", +1, 2.0},
                             {"min_angle", -1, 10.0}, {"max_angle", +1, 170.0}, {"warping", +1, 45.0},
                             {"skew", +1, none},      {"taper", +1, none},      {"scaled_jacobian", -1, 0.0}};
  for (int k = 0; k < 9; ++k) {
    const Criterion& c = crit[k];
    SCOPED_TRACE(c.name);
    double worst = std::nan("");
    int failing = 0;
    std::map<std::int64_t, double> by_id;
    for (std::size_t e = 0; e < o.values.size(); ++e) {
      const double v = o.values[e][std::size_t(k)];
      if (std::isnan(v)) continue;
      by_id[o.ids[e]] = v;
      if (std::isnan(worst) || (c.worse > 0 ? v > worst : v < worst)) worst = v;
      if (!std::isnan(c.hard) && (c.worse > 0 ? v > c.hard : v < c.hard)) ++failing;
    }
    ASSERT_TRUE(j["worst"][c.name].is_number());
    EXPECT_NEAR(j["worst"][c.name].get<double>(), worst, 1e-6 * std::max(1.0, std::abs(worst)));
    EXPECT_EQ(j["failing"][c.name].get<int>(), failing);
    // The element named as the worst has the worst value in VTK's judgement too (ties allowed).
    const auto id = j["worst_element"][c.name].get<std::int64_t>();
    ASSERT_TRUE(by_id.count(id)) << "worst element " << id;
    EXPECT_NEAR(by_id[id], worst, 1e-6 * std::max(1.0, std::abs(worst)));
  }
  // The figures the thesis profile gates on: 866 elements below aspect 0.5, none beyond 45 deg warping.
  EXPECT_EQ(j["failing"]["aspect"].get<int>(), 866);
  EXPECT_EQ(j["failing"]["edge_ratio"].get<int>(), 866);
  EXPECT_NEAR(j["worst"]["warping"].get<double>(), 38.06, 0.005);  // docs/quality.md, Validation
}

TEST(FeCheckCli, ProfileFileRelaxesTheGateAndTextReportRuns) {
  const auto path = tessera::test::out_dir("fe_quality") / "lax.json";
  tessera::io::write_file_atomic(path, R"({"name": "lax", "base": "none", "limits": {"warping": {"hard_max": 45}}})");
  const CliRun lax = run(deck("pynastran__W1000BOstat.dat") + " --profile " + path.string());
  EXPECT_EQ(lax.rc, 0) << lax.out;
  EXPECT_NE(lax.out.find("profile \"lax\""), std::string::npos) << lax.out;
  EXPECT_NE(lax.out.find("warping"), std::string::npos);
  const CliRun can = run(deck("pydyna__beer_can_mesh.k") + " --histograms");
  EXPECT_EQ(can.rc, 0) << can.out;  // well-shaped can: no hard violation with the thesis profile
  EXPECT_NE(can.out.find("histogram"), std::string::npos);
}

TEST(FeCheckCli, BadInputsFailWithAMessage) {
  const auto path = tessera::test::out_dir("fe_quality") / "typo.json";
  tessera::io::write_file_atomic(path, R"({"limits": {"warpage": {"hard_max": 45}}})");
  const CliRun bad = run(deck("pynastran__a101x.dat") + " --profile " + path.string());
  EXPECT_EQ(bad.rc, 1);
  EXPECT_NE(bad.out.find("unknown metric \"warpage\""), std::string::npos) << bad.out;
  const CliRun missing = run("/nonexistent/deck.bdf");
  EXPECT_EQ(missing.rc, 1);
  EXPECT_NE(missing.out.find("error"), std::string::npos) << missing.out;
}
