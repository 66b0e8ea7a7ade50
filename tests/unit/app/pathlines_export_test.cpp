// The pathlines panel's Export PyMOL... and Export JSON...: through the save dialog and the
// layer's export, the script PyMOL loads (tests/scripts/pymol_cgo_count.py, python3-pymol
// headless) holds as many paths, clusters and edge samples as the layer draws, the JSON the same
// clusters and edges; a layer with nothing to export and an unwritable target say why.
#include <gtest/gtest.h>

#include <fstream>
#include <set>

#include <nlohmann/json.hpp>

#include "gui_driver.hpp"
#include "run_command.hpp"
#include "tessera/app/layers/pathlines_export.hpp"
#include "tessera/app/layers/pathlines_layer.hpp"
#include "tessera/app/layers/registry.hpp"
#include "tessera/app/molecule_document.hpp"
#include "test_paths.hpp"

using namespace tessera;
using namespace tessera::app;
using test::GuiDriver;

namespace {

nlohmann::json count_in_pymol(const std::filesystem::path& script, int& rc, std::string& err) {
  const auto r = test::run_command("/usr/bin/python3 " + test::shell_quoted(test::source_dir("tests/scripts/pymol_cgo_count.py").string()) +
                                   " " + test::shell_quoted(script.string()));
  rc = r.rc;
  err = r.err;
  if (r.rc != 0) return {};
  const auto end = r.out.find_last_not_of('\n');
  const auto begin = r.out.rfind('\n', end);
  const std::size_t b = begin == std::string::npos ? 0 : begin + 1;
  return nlohmann::json::parse(r.out.substr(b, end - b + 1));
}

bool logged(const Workbench& wb, LogLevel level, const std::string& part) {
  for (const auto& e : wb.log.entries())
    if (e.level == level && e.text.find(part) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST(PathlinesPanel, ExportPymolAndJsonWriteWhatTheLayerDraws) {
  Workbench wb;
  GuiState gui;
  GuiDriver g(wb, gui);
  auto& d = dynamic_cast<MoleculeDocument&>(wb.open(test::shared_data("mol/traj/tem1/tem1_water_40ps.gro")));
  d.attach_trajectory(test::shared_data("mol/traj/tem1/tem1_water_40ps.xtc"));
  auto& l = dynamic_cast<PathlinesLayer&>(d.layers().add(make_molecule_layer("pathlines", d)));
  EXPECT_THROW((void)export_pathlines_pymol(l, test::out_dir("pathlines_export") / "none.py"), Error) << "nothing extracted yet";
  l.set_roi("sphere 61.06 61.14 32.25 8");
  l.extraction_params().persist = 5;
  l.extraction_params().extend_frames = 5;
  l.cluster_params().slow_speed = 1.2;
  l.cluster_params().min_run = 15;
  l.cluster_params().helper_merge_distance = 1.5;
  l.representation().mode = PathlineMode::clustered;
  l.extract_now();
  l.touch();
  g.frames(2);
  ASSERT_TRUE(g.has("pathlines0"));
  if (!g.has("pathlines0.export_pymol")) {
    g.click(g.center("pathlines0"));
    g.frames(1);
  }
  ASSERT_TRUE(g.has("pathlines0.export_pymol"));
  const mol::PathlineClusterResult& c = l.require_clusters();
  ASSERT_TRUE(c.status.ok()) << c.status.message;
  ASSERT_GT(c.edges.size(), 3u);
  std::size_t steps = 0;
  std::set<int> resids;
  for (const auto& p : c.smoothed) steps += p.size() - 1;
  for (const auto& m : l.pathlines()->molecules) resids.insert(m.resid);

  // Through the entry as a user would: to direct and back (the first click also focuses the panel).
  g.click(g.center("pathlines0.direct"));
  ASSERT_EQ(l.representation().mode, PathlineMode::direct);
  g.click(g.center("pathlines0.clustered"));
  ASSERT_EQ(l.representation().mode, PathlineMode::clustered);
  const auto dir = test::out_dir("pathlines_export");
  auto save_as = [&](const char* item, const char* name) {
    g.click(g.center(item));
    g.frames(1);
    ASSERT_TRUE(gui.browser.open && gui.browser.save_mode && gui.browser.save_action) << item << " opened no save dialog";
    gui.browser.dir = dir;
    gui.browser.filename = name;
    std::filesystem::remove(dir / name);
    g.frames(2);
    ASSERT_TRUE(g.has("browser.confirm"));
    g.click(g.center("browser.confirm"));
    g.frames(1);
    EXPECT_FALSE(gui.browser.open);
    std::string wrote = "wrote ";
    wrote.append((dir / name).string());
    EXPECT_TRUE(logged(wb, LogLevel::info, wrote)) << name;
  };
  save_as("pathlines0.export_pymol", "tem1.py");
  int rc = 0;
  std::string err;
  const auto j = count_in_pymol(dir / "tem1.py", rc, err);
  if (rc == 3) GTEST_SKIP() << "pymol is not installed (Debian python3-pymol): " << err;
  ASSERT_EQ(rc, 0) << err;
  const auto& o = j["objects"];
  EXPECT_EQ(o["pathlines"]["CYLINDER"], steps) << "one cylinder per step of every smoothed path";
  EXPECT_EQ(o["clusters"]["SPHERE"], c.clusters.size());
  EXPECT_EQ(o["edges"]["CYLINDER"], c.edges.size() * std::size_t(l.representation().edge_samples));
  for (int r : resids) {
    std::string object = "pathline_";
    object.append(std::to_string(r));
    EXPECT_TRUE(o.contains(object)) << r;
  }
  EXPECT_FALSE(o.contains("openings")) << "the layer computes no openings";

  save_as("pathlines0.export_json", "tem1.json");
  const auto js = nlohmann::json::parse(std::ifstream(dir / "tem1.json"));
  EXPECT_EQ(js["path_count"], l.paths().size());
  EXPECT_EQ(js["paths"].size(), l.paths().size());
  ASSERT_EQ(js["clusters"].size(), c.clusters.size());
  ASSERT_EQ(js["edges"].size(), c.edges.size());
  for (std::size_t e = 0; e < c.edges.size(); ++e) {
    EXPECT_EQ(js["edges"][e]["weight"], c.edges[e].weight);
    EXPECT_DOUBLE_EQ(double(js["edges"][e]["bezier"][1][0]), c.edges[e].bezier[1].x) << e;
  }
  EXPECT_EQ(js["paths"][0]["positions"].size(), c.smoothed[0].size());

  // A target in a folder that does not exist: the log says so, nothing is written.
  g.click(g.center("pathlines0.export_json"));
  g.frames(1);
  gui.browser.dir = dir / "no-such-folder";
  gui.browser.filename = "x.json";
  g.frames(2);
  g.click(g.center("browser.confirm"));
  g.frames(1);
  EXPECT_TRUE(logged(wb, LogLevel::error, "export to")) << "an unwritable target is reported";
  EXPECT_FALSE(std::filesystem::exists(dir / "no-such-folder" / "x.json"));
}
