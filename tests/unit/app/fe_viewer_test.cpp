// FE viewer logic without a GL context: Embree picking finds the element under a ray, box and
// lasso selections select what projects inside, metric colours follow the quality arrays, and the
// quality panel runs on ImGui's null backend.
#include <gtest/gtest.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "tessera/app/layers/quality_layer.hpp"
#include "tessera/app/mesh_document.hpp"
#include "tessera/app/picking/mesh_picking.hpp"
#include "tessera/app/panels.hpp"
#include "imgui_text.hpp"
#include "null_imgui.hpp"
#include "test_paths.hpp"

using namespace tessera;
using namespace tessera::app;

static MeshDocument& open_w1000(Workbench& wb) {
  return dynamic_cast<MeshDocument&>(wb.open(test::shared_data("fe/pynastran__W1000BOstat.dat")));
}

TEST(FeViewer, PickFindsTheElementUnderTheRay) {
  Workbench wb;
  auto& d = open_w1000(wb);
  const auto& m = d.model();
  int checked = 0, exact = 0;
  for (std::size_t s = 0; s < m.shell_count(); s += 397) {
    auto c = m.shell_corners(s);
    glm::dvec3 cen(0), n(0);
    int k = m.shell_corner_count(s);
    for (int i = 0; i < k; ++i) cen += m.node_position(std::size_t(c[i]));
    cen /= double(k);
    n = glm::normalize(glm::cross(m.node_position(std::size_t(c[1])) - m.node_position(std::size_t(c[0])),
                                  m.node_position(std::size_t(c[k - 1])) - m.node_position(std::size_t(c[0]))));
    // A ray from just off the element's centroid along its normal hits the element itself.
    auto p = pick(d, cen + n * 0.01, -n);
    ASSERT_TRUE(p);
    // The hit is at the centroid; where another part's element lies on top of this one (real
    // decks have coincident shells), that element may be the one reported.
    EXPECT_LT(glm::length(p->point - cen), 0.05) << "shell " << s;
    if (p->shell == std::int32_t(s)) {
      bool corner = false;
      for (int i = 0; i < k; ++i) corner |= p->node == c[i];
      EXPECT_TRUE(corner);
      ++exact;
    } else {
      // Which of two overlapping shells Embree reports depends on the CPU's SIMD width, so the
      // other one must at least be a shell of the same surface at that point: parallel and
      // through the hit point.
      auto c2 = m.shell_corners(std::size_t(p->shell));
      int k2 = m.shell_corner_count(std::size_t(p->shell));
      glm::dvec3 a = m.node_position(std::size_t(c2[0]));
      glm::dvec3 n2 = glm::normalize(glm::cross(m.node_position(std::size_t(c2[1])) - a,
                                                m.node_position(std::size_t(c2[k2 - 1])) - a));
      EXPECT_GT(std::abs(glm::dot(n, n2)), 0.99) << "shell " << s << " hit " << p->shell;
      EXPECT_LT(std::abs(glm::dot(p->point - a, n2)), 0.05) << "shell " << s << " hit " << p->shell;
    }
    ++checked;
  }
  EXPECT_GT(checked, 10);
  EXPECT_GE(exact, checked * 3 / 4);
}

TEST(FeViewer, BoxAndLassoSelectWhatProjectsInside) {
  Workbench wb;
  auto& d = open_w1000(wb);
  wb.camera().set_view(StandardView::front);
  wb.fit_view();
  glm::dmat4 vp = wb.camera().proj(1.0) * wb.camera().view();
  std::vector<glm::dvec2> all = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  EXPECT_EQ(select_in_polygon(d, all, vp, false, false), d.model().node_count());
  EXPECT_EQ(select_in_polygon(d, all, vp, true, false), d.model().shell_count());
  // Lasso: the left half triangle selects a strict, non-empty subset; adding keeps the old ones.
  std::vector<glm::dvec2> tri = {{-1, -1}, {0, -1}, {-1, 1}};
  auto n = select_in_polygon(d, tri, vp, false, false);
  EXPECT_GT(n, 0u);
  EXPECT_LT(n, d.model().node_count());
  for (auto v : d.selection().nodes) {
    glm::dvec4 c = vp * glm::dvec4(d.model().node_position(std::size_t(v)), 1.0);
    EXPECT_LE(c.x / c.w + (c.y / c.w + 1) / 2, 0.0 + 1e-9);  // inside x <= -(y+1)/2... the triangle's hypotenuse
  }
  d.clear_selection();
  EXPECT_TRUE(d.selection().nodes.empty());
}

// Expected colours are written down, not computed by the ramp code: matplotlib's viridis at 0,
// 0.5 and 1 (_cm_listed.py: #440154, #21918c, #fde725), the documented not-applicable grey and
// fail red (quality_colors.hpp), each within 1 per channel (8-bit rounding).
static testing::AssertionResult is_colour(Rgba c, int r, int g, int b) {
  if (std::abs(red(c) - r) <= 1 && std::abs(green(c) - g) <= 1 && std::abs(blue(c) - b) <= 1) return testing::AssertionSuccess();
  return testing::AssertionFailure() << "got (" << int(red(c)) << "," << int(green(c)) << "," << int(blue(c)) << "), expected ("
                                     << r << "," << g << "," << b << ")";
}

TEST(FeViewer, MetricColoursAreTheRampsKnownColours) {
  Workbench wb;
  auto& d = open_w1000(wb);
  d.quality_colors().set_visible(true);
  auto& rep = d.quality_colors().params();
  rep.metric = fe::Metric::warping;
  rep.highlight_failing = false;
  const auto& w = d.require_quality().quality.field[fe::Metric::warping];
  const std::size_t worst = std::size_t(std::max_element(w.begin(), w.end()) - w.begin());
  ASSERT_GT(w[worst], 30.0);
  // Default range 45 -> 0 deg: flat elements (below half a table step, 45/255/2 deg) are the bright end.
  auto colors = d.element_colors();
  ASSERT_EQ(colors.size(), d.model().shell_count());
  int flat = 0;
  for (std::size_t s = 0; s < w.size(); ++s)
    if (w[s] < 0.05) {
      EXPECT_TRUE(is_colour(colors[s], 253, 231, 37)) << "shell " << s << " warping " << w[s];
      ++flat;
    }
  EXPECT_GT(flat, 1000);
  // The worst element at the dark end, then at the midpoint of the range.
  rep.range_lo = w[worst];
  rep.range_hi = 0.0;
  EXPECT_TRUE(is_colour(d.element_colors()[worst], 68, 1, 84));
  rep.range_lo = 2 * w[worst];
  EXPECT_TRUE(is_colour(d.element_colors()[worst], 33, 145, 140));
  // Skew is not defined for triangles: grey. Aspect failing (shortest / longest edge < 0.5, the
  // thesis bound, measured here from the corners): the fail red; the others are on the ramp.
  rep.range_lo.reset();
  rep.range_hi.reset();
  rep.metric = fe::Metric::skew;
  colors = d.element_colors();
  const auto& m = d.model();
  for (std::size_t s = 0; s < m.shell_count(); ++s)
    if (m.shell_corner_count(s) == 3) {
      EXPECT_TRUE(is_colour(colors[s], 128, 128, 128)) << "triangle " << s;
    }
  rep.metric = fe::Metric::aspect;
  rep.highlight_failing = true;
  colors = d.element_colors();
  int failing = 0;
  for (std::size_t s = 0; s < m.shell_count(); ++s) {
    const int k = m.shell_corner_count(s);
    double lo = 1e300, hi = 0;
    for (int i = 0; i < k; ++i) {
      const double e = glm::length(m.node_position(std::size_t(m.shell_corners(s)[(i + 1) % k])) - m.node_position(std::size_t(m.shell_corners(s)[i])));
      lo = std::min(lo, e);
      hi = std::max(hi, e);
    }
    const double aspect = lo / hi;
    if (std::abs(aspect - 0.5) < 1e-9) continue;  // on the bound: rounding decides
    const bool red = is_colour(colors[s], 228, 26, 28);
    EXPECT_EQ(red, aspect < 0.5) << "shell " << s << " aspect " << aspect;
    failing += aspect < 0.5;
  }
  EXPECT_EQ(failing, 866);
}

TEST(FeViewer, QualityPanelRunsOnNullBackend) {
  test::NullImGui imgui;
  Workbench wb;
  GuiState gui;
  auto& d = open_w1000(wb);
  d.quality_colors().set_visible(true);
  gui.pick = GuiState::Pick{0, 10, d.model().shell_corners(10)[0], {}};
  for (int i = 0; i < 2; ++i) imgui.frame([&] { draw_panels(wb, gui); });
  const ImDrawData* dd = ImGui::GetDrawData();
  EXPECT_GT(dd->TotalVtxCount, 500);
  // The text it drew: the README counts, warping's worst value (38.06 deg, VTK-checked in
  // test_fe_quality) and nothing beyond the 45 deg limit.
  const std::string text = test::drawn_text("Quality");
  EXPECT_TRUE(test::shows(text, "5740 shells (5641 quads, 99 trias)")) << text;
  EXPECT_TRUE(test::shows(text, "warping: 0 beyond hard limit")) << text;
  EXPECT_TRUE(test::shows(text, "worst 38.06")) << text;
  // Every non-empty histogram bin is drawn as a bar in the colour its elements have in the
  // viewport (the ramp at the bin centre).
  std::set<ImU32> drawn;
  for (int l = 0; l < dd->CmdListsCount; ++l)
    for (const ImDrawVert& v : dd->CmdLists[l]->VtxBuffer) drawn.insert(v.col);
  const auto& h = d.require_quality().report.criteria[std::size_t(fe::Metric::warping)].histogram;
  const auto p = d.quality_colors().color_params();
  int bars = 0;
  for (std::size_t i = 0; i < h.counts.size(); ++i) {
    if (h.counts[i] == 0) continue;
    const double t = std::clamp((h.lo + (double(i) + 0.5) * h.bin_width() - p.lo) / (p.hi - p.lo), 0.0, 1.0);
    const Rgba c = fe::ramp_color(p.ramp, t);
    EXPECT_TRUE(drawn.count(IM_COL32(red(c), green(c), blue(c), alpha(c)))) << "bin " << i;
    ++bars;
  }
  EXPECT_GE(bars, 3);
}
