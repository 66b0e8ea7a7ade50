// Sessions under tests/sessions rendered through `tessera render`'s code path on EGL and on OSMesa,
// compared with the committed references (tests/golden, Mesa version in tests/golden/MESA.txt).
#include <gtest/gtest.h>

#include "golden.hpp"
#include "tessera/app/headless.hpp"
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
}

static const GoldenCase kCases[] = {
    {"shark_edges", {}},      // real mesh (CGAL shark, OFF), flat shading with the element-edge overlay
    {"crn_spacefill", {}},    // 1CRN spacefill, CPK colours, van der Waals radii
    {"sphere_in_mesh", {}},   // a sulfur impostor half-sunk into a plane: depth at the intersection
    {"w1000_parts", {}},      // a real Nastran deck coloured by part with edges
    {"crn_ball_and_stick", {}},
    {"w1000_warping", {}},    // colour by warping, failing in red, Fig. 2.11 diagonals (thick/thin, yellow/red)
    {"wingbox_topology", {}}, // colour by part, boundary edges orange, T-joint edges magenta
    {"aon_chains", {}},       // 1AON (58,870 atoms) spacefill coloured by chain
    {"tem1_no_water", {}},    // TEM-1 trajectory frame 150 (streamed XTC), water hidden
    {"tem1_water_lines", {}}, // the same frame, protein ball-and-stick, water as lines
    {"tem1_rmsf", {}},        // TEM-1 aligned on the backbone, coloured by RMSF over the 200 frames  // cylinder impostors for bonds, sphere impostors for atoms
};

INSTANTIATE_TEST_SUITE_P(Sessions, Golden,
                         ::testing::Combine(::testing::ValuesIn(kCases), ::testing::Values(render::Backend::egl, render::Backend::osmesa)),
                         [](const auto& info) {
                           return std::string(std::get<0>(info.param).session) + "_" + render::to_string(std::get<1>(info.param));
                         });
