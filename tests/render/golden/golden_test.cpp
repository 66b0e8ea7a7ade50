// Sessions under tests/sessions rendered through `tessera render`'s code path on EGL and on OSMesa,
// compared with the committed references (tests/golden, Mesa version in tests/golden/MESA.txt).
#include <gtest/gtest.h>

#include "golden.hpp"
#include "golden_content.hpp"
#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

#include "tessera/app/headless.hpp"
#include "tessera/io/atomic_file.hpp"
#include "tessera/io/fe/fe_io.hpp"
#include "test_paths.hpp"

using namespace tessera;

struct GoldenCase {
  const char* session;  // tests/sessions/<session>.json
  test::GoldenTolerance tolerance;
};

class Golden : public ::testing::TestWithParam<std::tuple<GoldenCase, render::Backend>> {};

TEST_P(Golden, MatchesReference) {
  auto [c, backend] = GetParam();
  Image img = app::render_session(test::source_dir("tests/sessions") / (std::string(c.session) + ".json"), {.backend = backend});
  // One reference per session: both backends must reproduce it (the update writes it from egl).
  if (test::updating_goldens() && backend != render::Backend::egl) GTEST_SKIP() << "references are written from egl";
  auto outcome = test::compare_with_golden(img, c.session, c.tolerance);
  EXPECT_TRUE(outcome.matched) << c.session << " on " << render::to_string(backend) << ": " << outcome.message;
  test::expect_content(c.session, img);  // what the picture must show, whatever the reference says
}

static const GoldenCase kCases[] = {
    {"shark_edges", {}},      // real mesh (CGAL shark, OFF), flat shading with the element-edge overlay
    {"crn_spacefill", {}},    // 1CRN spacefill, CPK colours, van der Waals radii
    {"sphere_in_mesh", {}},   // a sulfur impostor half-sunk into a plane: depth at the intersection
    {"w1000_parts", {}},      // a real Nastran deck coloured by part with edges
    {"crn_ball_and_stick", {}},
    {"w1000_warping", {}},    // colour by warping, Fig. 2.11 diagonals (thick/thin); none beyond 45 deg, so no red (see StricterWarpLimitTurnsRed)
    {"wingbox_topology", {}}, // colour by part, boundary edges orange, T-joint edges magenta
    {"aon_chains", {}},       // 1AON (58,870 atoms) spacefill coloured by chain
    {"tem1_no_water", {}},    // TEM-1 trajectory frame 150 (streamed XTC), water hidden
    {"tem1_water_lines", {}}, // the same frame, protein ball-and-stick, water as lines
    {"w1000_min_angle", {}},  // colour by min angle 30 .. 90 deg; its relaxed counterpart is relax_golden_test.cpp
    {"w1000_holes", {}},      // W1000 in grey, its boundary loops by class: 18 holes red, outer boundaries grey-blue, open chains yellow (docs/holes.md)
    {"fold_hole_fill", {}},   // a 90-degree fold with a hole across it after `tessera fe fill` (data/fold_hole_filled.bdf): the patch in its own part's colour, the feature line drawn on through it
    {"shark_min_angle", {}},  // the CGAL shark (10,192 triangles) by min angle 10 .. 90 deg: many slivers, red below the 10 deg hard limit
    {"shark_remeshed_min_angle", {}},  // the same after `tessera fe remesh` (data/shark_remeshed.off, docs/remesh.md): quads near 90 deg
    {"crn_cartoon_ss", {}},         // 1CRN cartoon by secondary structure: two helices as red ribbons, the small sheet as blue arrows
    {"aon_cartoon_chain", {}},      // 1AON (8,029 residues, 21 chains) cartoon by chain
    {"tem1_cartoon_frame100", {}},  // TEM-1 trajectory frame 100, DSSP of that frame (recompute_per_frame), protein only
    {"crn_ses_closeup", {}},    // 1CRN SES close-up (thesis Fig. 3.20): spheres, tori and concave triangles meeting without cracks
    {"ses_spindle", {}},        // two atoms with a spindle torus (Fig. 3.18b): the spindle cut away, two cusps
    {"aon_ses_chain", {}},      // 1AON SES by chain: 58,870 atoms, 250k patches
    {"tem1_ses_frame100", {}},  // the SES of TEM-1's protein on trajectory frame 100, by residue type
    {"crn_haptics_contact", {}},  // the haptic stylus (orange) pressed into 1CRN's SES, resting on it, its contact point crimson
    {"tem1_pathlines_direct", {}},     // TEM-1's waters through 8 Å around Ser70 OG (persist 5, extended 5 frames), every path a tube coloured by time, speed and direction (Fig. 3.28)
    {"tem1_pathlines_clustered", {}},  // the same paths clustered (Figs. 3.30-3.32): green slow clusters, grey helpers, yellow-to-blue Bézier edges over the thin smoothed paths
    {"tem1_solvent_filter", {}},  // TEM-1 frame 150: the waters within 3 Å of the protein's vdW surface (thesis §3.6.1), blue near to red far
    {"dti_small64d_direction", {}},  // small_64D tracked at FA 0.2 (seeds FA > 0.3), hyperstreamline tubelets by principal direction over the FA slice k = 2 (thesis Fig. 3.42b)
    {"dti_small64d_westin", {}},     // the same tubelets by Westin (Fig. 3.36): linear green, planar yellow, isotropic red
    {"tem1_rmsf", {}},        // TEM-1 aligned on the backbone, coloured by RMSF over the 200 frames  // cylinder impostors for bonds, sphere impostors for atoms
};

INSTANTIATE_TEST_SUITE_P(Sessions, Golden,
                         ::testing::Combine(::testing::ValuesIn(kCases), ::testing::Values(render::Backend::egl, render::Backend::osmesa)),
                         [](const auto& info) {
                           return std::string(std::get<0>(info.param).session) + "_" + render::to_string(std::get<1>(info.param));
                         });

// The w1000_warping golden has no red because no W1000 quad warps beyond 45 deg. With the hard
// limit at 30 deg, the quads above it (measured here from the corners, not by the code under test)
// turn red, and so do their diagonals.
TEST(GoldenContent, StricterWarpLimitTurnsRed) {
  const auto src = test::source_dir("tests/sessions/w1000_warping.json");
  nlohmann::json s = nlohmann::json::parse(io::read_file(src));
  auto& doc = s["fe"]["documents"][0];
  const auto deck = (src.parent_path() / doc["path"].get<std::string>()).lexically_normal();
  doc["path"] = deck.string();
  doc["quality_profile"] = {{"name", "strict"}, {"base", "thesis"}, {"limits", {{"warping", {{"hard_max", 30.0}, {"target_max", 15.0}}}}}};
  const auto strict = test::out_dir("golden") / "w1000_warping_strict.json";
  io::write_file_atomic(strict, s.dump(2));
  // Quads of the isolated part warped beyond 30 deg: the larger angle of the two diagonal splits.
  const fe::FeModel m = io::read_fe_model(deck);
  const std::int64_t part = doc["isolated_parts"][0].get<std::int64_t>();
  int beyond = 0;
  for (std::size_t e = 0; e < m.shell_count(); ++e) {
    if (m.shell_corner_count(e) != 4 || m.part(m.shell_part(e)).id != part) continue;
    glm::dvec3 p[4];
    for (int k = 0; k < 4; ++k) p[k] = m.node_position(std::size_t(m.shell_corners(e)[k]));
    auto angle = [](glm::dvec3 a, glm::dvec3 b) { return glm::degrees(std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0, 1.0))); };
    const double w = std::max(angle(glm::cross(p[1] - p[0], p[2] - p[0]), glm::cross(p[2] - p[0], p[3] - p[0])),
                              angle(glm::cross(p[2] - p[1], p[3] - p[1]), glm::cross(p[3] - p[1], p[0] - p[1])));
    beyond += w > 30.0;
  }
  ASSERT_GT(beyond, 0);
  const Image img = app::render_session(strict);
  EXPECT_GT(test::count(img, test::is_red), 500u) << beyond << " quads beyond 30 deg";
  const Image plain = app::render_session(src);
  EXPECT_EQ(test::count(plain, test::is_red), 0u);
}
