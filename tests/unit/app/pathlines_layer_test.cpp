// The pathlines layer on TEM-1 in water (200 frames, 8,512 waters): a session keeps its settings,
// an extraction finds the visits the MDAnalysis oracle found (docs/pathlines.md: r = 8 Å around
// Ser70 OG, 147 visits of 36 molecules, mean residence 4.733 ps, so 3,479 frames inside), direct
// mode draws one sphere per vertex and one cylinder per segment in the documented colours (red at
// frame 0, blue at the last; grey from fast_speed on), clustered mode re-clusters without
// extracting again, and a cancelled job keeps the paths there were.
#include <gtest/gtest.h>

#include <fstream>
#include <numeric>
#include <thread>

#include "tessera/app/layers/pathline_colors.hpp"
#include "tessera/app/layers/pathlines_layer.hpp"
#include "tessera/app/layers/registry.hpp"
#include "tessera/app/molecule_document.hpp"
#include "tessera/app/workbench.hpp"
#include "tessera/core/status.hpp"
#include "test_paths.hpp"

using namespace tessera;
using namespace tessera::app;
using nlohmann::json;

namespace {

// Ser70 OG at frame 0 (tem1_water_40ps.gro atom 717), 8 Å: the oracle's second sphere.
const char* kRoi = "sphere 61.06 61.14 32.25 8";

MoleculeDocument& open_tem1(Workbench& wb) {
  auto& d = dynamic_cast<MoleculeDocument&>(wb.open(test::shared_data("mol/traj/tem1/tem1_water_40ps.gro")));
  d.attach_trajectory(test::shared_data("mol/traj/tem1/tem1_water_40ps.xtc"));
  return d;
}

PathlinesLayer& add_pathlines(MoleculeDocument& d) {
  auto& l = dynamic_cast<PathlinesLayer&>(d.layers().add(make_molecule_layer("pathlines", d)));
  l.set_roi(kRoi);
  l.request_extraction();
  return l;
}

std::size_t vertex_count(const PathlinesLayer& l) {
  std::size_t n = 0;
  for (const auto* p : l.paths()) n += p->positions.size();
  return n;
}

}  // namespace

TEST(PathlinesLayer, SettingsRoundTripThroughTheSession) {
  auto dir = test::out_dir("pathlines_layer");
  json s = {{"format", "tessera-session"}, {"version", 1}, {"workspace", "mol"},
            {"mol", {{"documents", {{{"path", test::shared_data("mol/traj/tem1/tem1_water_40ps.gro").string()},
                                     {"trajectory", test::shared_data("mol/traj/tem1/tem1_water_40ps.xtc").string()},
                                     {"representations", {{{"type", "pathlines"}, {"roi", kRoi}, {"persist", 4}, {"extend_frames", 3},
                                                           {"mode", "clustered"}, {"tube_radius", 0.2}, {"color_speed", false},
                                                           {"slow_speed", 1.5}, {"smooth_half_width", 3}, {"plugin", 7}}}}}}}}}};
  std::ofstream(dir / "pathlines.json") << s.dump();
  Workbench wb;
  wb.load_session(dir / "pathlines.json");
  auto& d = dynamic_cast<MoleculeDocument&>(*wb.workspace(WorkspaceKind::mol).documents.at(0));
  auto* l = d.layers().find_as<PathlinesLayer>();
  ASSERT_TRUE(l);
  EXPECT_EQ(l->representation().roi, kRoi);
  EXPECT_EQ(l->representation().mode, PathlineMode::clustered);
  EXPECT_DOUBLE_EQ(l->representation().tube_radius, 0.2);
  EXPECT_FALSE(l->representation().color_speed);
  EXPECT_EQ(l->extraction_params().persist, 4u);
  EXPECT_EQ(l->extraction_params().extend_frames, 3u);
  EXPECT_DOUBLE_EQ(l->cluster_params().slow_speed, 1.5);
  EXPECT_EQ(l->cluster_params().smooth_half_width, 3);
  EXPECT_TRUE(l->extraction_requested()) << "a session with a ROI asks for its paths";
  const json saved = l->save();
  EXPECT_EQ(saved["plugin"], 7);
  EXPECT_EQ(saved["type"], "pathlines");
  EXPECT_EQ(saved["mode"], "clustered");
  EXPECT_EQ(saved["persist"], 4);
  EXPECT_DOUBLE_EQ(saved["slow_speed"].get<double>(), 1.5);
  // A bad ROI and a value out of range are refused naming the key; nothing changes.
  for (auto [key, value] : {std::pair<const char*, json>{"roi", "sphere 1 2 3"}, {"slow_speed", -1.0}}) {
    json bad = saved;
    bad[key] = value;
    try {
      l->apply_settings(bad);
      ADD_FAILURE() << key;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(l->representation().roi, kRoi);
  EXPECT_DOUBLE_EQ(l->cluster_params().slow_speed, 1.5);
}

TEST(PathlinesLayer, DirectModeDrawsEveryOracleVisitAsATube) {
  Workbench wb;
  auto& d = open_tem1(wb);
  PathlinesLayer& l = add_pathlines(d);
  const LayerBatches& b = l.batches();
  ASSERT_TRUE(l.stats().status.ok()) << l.stats().status.message;
  EXPECT_EQ(l.stats().path_count, 147u);
  EXPECT_EQ(l.stats().molecule_count, 36u);
  EXPECT_EQ(l.stats().entries, 132u);
  EXPECT_EQ(l.stats().exits, 126u);
  ASSERT_EQ(l.paths().size(), 147u);
  // 147 visits × 4.733 ps / 0.2 ps: 3,479 frames inside, one vertex each (no extension).
  EXPECT_EQ(vertex_count(l), 3479u);
  ASSERT_EQ(b.spheres.size(), 1u);
  ASSERT_EQ(b.cylinders.size(), 1u);
  EXPECT_EQ(b.spheres[0].center_radius.size(), 3479u);
  EXPECT_EQ(b.cylinders[0].start_radius.size(), 3479u - 147u) << "one segment fewer than vertices per path";
  EXPECT_EQ(b.cylinders[0].colors.size(), 2 * b.cylinders[0].start_radius.size());
  for (const auto& s : b.spheres[0].center_radius) EXPECT_FLOAT_EQ(s.w, float(l.representation().tube_radius));
}

TEST(PathlinesLayer, TimeIsRedAtTheFirstFrameAndBlueAtTheLast) {
  Workbench wb;
  auto& d = open_tem1(wb);
  PathlinesLayer& l = add_pathlines(d);
  l.representation().color_speed = false;
  l.representation().color_direction = false;
  l.touch();
  const auto& s = l.batches().spheres.at(0);
  bool saw_start = false, saw_end = false;
  std::size_t offset = 0;
  for (const auto* p : l.paths()) {
    const std::size_t n = p->positions.size();
    if (p->path_first_frame == 0) {
      EXPECT_EQ(s.colors[offset], pack_rgba(255, 0, 0));
      saw_start = true;
    }
    if (p->path_first_frame + n == 200) {
      EXPECT_EQ(s.colors[offset + n - 1], pack_rgba(0, 0, 255));
      saw_end = true;
    }
    offset += n;
  }
  EXPECT_TRUE(saw_start && saw_end) << "TEM-1 has waters inside at frame 0 and at frame 199";
  // Speed on: from fast_speed on a vertex is grey (r = g = b), measured here from the positions
  // (central differences, 0.2 ps per frame), on raw paths.
  l.cluster_params().smooth_half_width = 0;
  l.representation().color_speed = true;
  l.representation().fast_speed = 5.0;
  l.touch();
  const auto& g = l.batches().spheres.at(0);
  offset = 0;
  int grey = 0, saturated = 0;
  for (const auto* p : l.paths()) {
    const auto& x = p->positions;
    for (std::size_t i = 1; i + 1 < x.size(); ++i) {
      const double v = glm::distance(x[i - 1], x[i + 1]) / 0.4;
      const Rgba c = g.colors[offset + i];
      if (v >= 5.05) {
        EXPECT_TRUE(red(c) == green(c) && green(c) == blue(c)) << v << " Å/ps";
        ++grey;
      } else if (v < 1.0) {
        saturated += std::max({red(c), green(c), blue(c)}) - std::min({red(c), green(c), blue(c)}) > 150;
      }
    }
    offset += x.size();
  }
  EXPECT_GT(grey, 10);
  EXPECT_GT(saturated, 10);
}

TEST(PathlinesLayer, DirectionRampMovesWithTheAnimationNotTheGeometry) {
  Workbench wb;
  auto& d = open_tem1(wb);
  PathlinesLayer& l = add_pathlines(d);
  const std::vector<Rgba> before = l.batches().spheres.at(0).colors;
  const std::vector<glm::vec4> where = l.batches().spheres.at(0).center_radius;
  l.advance_animation(0.25);  // 2.5 frames at the default 10 frames/s
  EXPECT_DOUBLE_EQ(l.animation_frames(), 0.25 * l.representation().ramp_fps);
  const auto& after = l.batches().spheres.at(0);
  EXPECT_EQ(after.center_radius, where);
  EXPECT_NE(after.colors, before);
  EXPECT_EQ(l.stats().extractions, 1u);
  // The ramp's brightness: 0.45 at the start of a repeat, rising to 1 at its end.
  EXPECT_DOUBLE_EQ(direction_luminance(0.0), 0.45);
  EXPECT_NEAR(direction_luminance(0.999), 0.999, 1e-3);
  EXPECT_DOUBLE_EQ(direction_luminance(1.0), 0.45);
}

TEST(PathlinesLayer, ReclusteringDoesNotExtractAgain) {
  Workbench wb;
  auto& d = open_tem1(wb);
  PathlinesLayer& l = add_pathlines(d);
  l.representation().mode = PathlineMode::clustered;
  l.representation().show_paths = false;
  l.touch();
  const LayerBatches& b = l.batches();
  ASSERT_EQ(l.stats().extractions, 1u);
  ASSERT_EQ(l.stats().clusterings, 1u);
  const mol::PathlineClusterResult& c = l.require_clusters();
  ASSERT_TRUE(c.status.ok()) << c.status.message;
  ASSERT_FALSE(c.clusters.empty());
  ASSERT_EQ(b.spheres.size(), 1u);
  const int n = l.representation().edge_samples;
  EXPECT_EQ(b.spheres[0].center_radius.size(), c.clusters.size() + c.edges.size() * (n + 1));
  EXPECT_EQ(b.cylinders.at(0).start_radius.size(), c.edges.size() * n);
  for (std::size_t k = 0; k < c.clusters.size(); ++k) {
    const double r = c.clusters[k].helper ? l.representation().helper_scale * c.clusters[k].radius : c.clusters[k].radius;
    EXPECT_FLOAT_EQ(b.spheres[0].center_radius[k].w, float(std::max(r, 0.05)));
    EXPECT_EQ(b.spheres[0].colors[k], c.clusters[k].helper ? l.representation().helper_cluster_color : l.representation().slow_cluster_color);
  }
  if (!c.edges.empty()) {  // an edge leaves yellow and arrives blue
    const auto& cols = b.cylinders[0].colors;
    EXPECT_EQ(cols.front(), pack_rgba(255, 217, 0));
    EXPECT_EQ(cols[2 * n - 1], pack_rgba(26, 64, 255));
  }
  const std::size_t slow_before = c.slow_vertices;
  l.cluster_params().slow_speed = 0.5 * l.cluster_params().slow_speed;
  l.touch();
  (void)l.batches();
  EXPECT_EQ(l.stats().clusterings, 2u);
  EXPECT_EQ(l.stats().extractions, 1u) << "clustering parameters never read the trajectory again";
  EXPECT_LT(l.require_clusters().slow_vertices, slow_before) << "half the threshold, fewer slow vertices";
  l.representation().edge_radius = 0.3;
  l.touch();
  (void)l.batches();
  EXPECT_EQ(l.stats().clusterings, 2u) << "a drawing setting does not cluster again";
  // Persistence is an extraction setting: the paths come again, each at least 5 frames long.
  l.extraction_params().persist = 5;
  l.request_extraction();
  l.touch();
  (void)l.batches();
  EXPECT_EQ(l.stats().extractions, 2u);
  EXPECT_LT(l.stats().path_count, 147u);
  for (const auto* p : l.paths()) EXPECT_GE(p->frames(), 5u);
}

TEST(PathlinesLayer, ACancelledJobKeepsThePathsThereWere) {
  Workbench wb;
  auto& d = open_tem1(wb);
  PathlinesLayer& l = add_pathlines(d);
  (void)l.batches();
  ASSERT_EQ(l.stats().path_count, 147u);
  l.extraction_params().persist = 10;
  l.request_extraction();
  JobRunner runner(1);
  // A job in front keeps ours queued, so the cancel lands before it starts (no race on timing).
  std::atomic<bool> release{false};
  runner.submit("blocker", [&](Progress&) { while (!release) std::this_thread::yield(); });
  auto job = l.take_extraction_work();
  l.set_job(&runner, runner.submit("pathlines", std::move(job.work), std::move(job.done)));
  EXPECT_TRUE(l.extracting());
  l.cancel_extraction();
  release = true;
  runner.wait_all();
  EXPECT_FALSE(l.poll_extraction());
  EXPECT_FALSE(l.extracting());
  EXPECT_EQ(l.stats().status.code, StatusCode::cancelled);
  EXPECT_EQ(l.stats().path_count, 147u);
  EXPECT_EQ(l.stats().extractions, 1u);
  EXPECT_TRUE(l.extraction_stale()) << "persist 10 is still to be extracted";
  // Run to the end on the runner, the result is taken on the next poll.
  auto again = l.take_extraction_work();
  l.set_job(&runner, runner.submit("pathlines", std::move(again.work), std::move(again.done)));
  runner.wait_all();
  EXPECT_TRUE(l.poll_extraction());
  EXPECT_EQ(l.stats().extractions, 2u);
  EXPECT_FALSE(l.extraction_stale());
  for (const auto* p : l.paths()) EXPECT_GE(p->frames(), 10u);
}

// The guard on fitted edges (analytic cases): a straight cubic and a bent one within a few chords
// pass; a non-finite control point or one 100 chords away is refused (drawn straight).
TEST(PathlinesLayer, DivergedBezierEdgesAreRefused) {
  const glm::dvec3 a(0.0), b(3.0, 0.0, 0.0);
  EXPECT_TRUE(plausible_bezier({a, glm::dvec3(1, 0, 0), glm::dvec3(2, 0, 0), b}));
  EXPECT_TRUE(plausible_bezier({a, glm::dvec3(1, 5, 0), glm::dvec3(2, 5, 0), b}));
  EXPECT_FALSE(plausible_bezier({a, glm::dvec3(1, 300, 0), glm::dvec3(2, 0, 0), b}));
  EXPECT_FALSE(plausible_bezier({a, glm::dvec3(1, 0, 0), glm::dvec3(2, 0, 0), glm::dvec3(std::nan(""), 0, 0)}));
}

// TEM-1 as the sessions draw it (persist 5, extended 5 frames; the session's clustering and the
// defaults): every fitted edge passes the guard, so none is drawn straight. Before fit_bezier had
// step control, 3 of 16 edges were (control points 1e6–1e8 Å away).
TEST(PathlinesLayer, NoEdgeOfTem1IsStraightenedByTheGuard) {
  Workbench wb;
  auto& d = open_tem1(wb);
  PathlinesLayer& l = add_pathlines(d);
  l.extraction_params().persist = 5;
  l.extraction_params().extend_frames = 5;
  l.representation().mode = PathlineMode::clustered;
  l.touch();
  (void)l.batches();
  ASSERT_TRUE(l.stats().status.ok()) << l.stats().status.message;
  for (bool session : {false, true}) {
    if (session) {
      l.cluster_params().slow_speed = 1.2;
      l.cluster_params().min_run = 15;
      l.cluster_params().helper_merge_distance = 1.5;
    }
    const mol::PathlineClusterResult& c = l.require_clusters();
    ASSERT_TRUE(c.status.ok()) << c.status.message;
    ASSERT_GE(c.edges.size(), 5u) << (session ? "session" : "defaults");
    EXPECT_EQ(l.stats().straightened_edges, 0u) << (session ? "session" : "defaults");
    for (const auto& e : c.edges) EXPECT_TRUE(plausible_bezier(e.bezier)) << e.from << "->" << e.to;
  }
}
