// FE viewer logic without a GL context: Embree picking finds the element under a ray, box and
// lasso selections select what projects inside, metric colours follow the quality arrays, and the
// quality panel runs on ImGui's null backend.
#include <gtest/gtest.h>
#include <imgui.h>

#include <algorithm>
#include <set>

#include "tessera/app/layers/quality_layer.hpp"
#include "tessera/app/mesh_document.hpp"
#include "tessera/app/picking/mesh_picking.hpp"
#include "tessera/app/panels.hpp"
#include "tessera/fe/quality/quality_colors.hpp"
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

TEST(FeViewer, MetricColoursFollowTheQualityArrays) {
  Workbench wb;
  auto& d = open_w1000(wb);
  d.quality_colors().set_visible(true);
  d.quality_colors().params().metric = fe::Metric::warping;
  d.quality_colors().params().highlight_failing = false;
  d.quality_colors().touch();
  auto colors = d.element_colors();
  const auto& w = d.require_quality().quality.field[fe::Metric::warping];
  auto expect = fe::quality_colors(w, d.quality_colors().color_params());
  ASSERT_EQ(colors.size(), expect.size());
  EXPECT_EQ(colors, expect);
  // The worst-warped element (38 deg) and a flat one get different colours.
  auto worst = std::max_element(w.begin(), w.end()) - w.begin();
  EXPECT_NE(colors[std::size_t(worst)], colors[0]);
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
