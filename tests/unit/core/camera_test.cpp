#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "tessera/core/camera.hpp"

using namespace tessera;

static glm::dvec3 project(const Camera& c, const glm::dvec3& p, double aspect = 1.0) {
  glm::dvec4 clip = c.proj(aspect) * c.view() * glm::dvec4(p, 1.0);
  return glm::dvec3(clip) / clip.w;
}

TEST(Camera, FitKeepsEveryCornerOfTheBoundsInView) {
  for (auto proj : {Projection::perspective, Projection::orthographic})
    for (auto v : {StandardView::front, StandardView::top, StandardView::iso, StandardView::left}) {
      Camera c;
      c.projection = proj;
      c.set_view(v);
      Bounds b;
      b.add({1000, -20, 5});
      b.add({1400, 80, 60});
      c.fit(b);
      for (int i = 0; i < 8; ++i) {
        glm::dvec3 p(i & 1 ? b.hi.x : b.lo.x, i & 2 ? b.hi.y : b.lo.y, i & 4 ? b.hi.z : b.lo.z);
        glm::dvec3 ndc = project(c, p);
        EXPECT_LE(std::abs(ndc.x), 1.0);
        EXPECT_LE(std::abs(ndc.y), 1.0);
        EXPECT_GT(ndc.z, -1.0);
        EXPECT_LT(ndc.z, 1.0);
      }
      EXPECT_NEAR(glm::length(glm::dvec2(project(c, b.center()))), 0.0, 1e-9);
    }
}

TEST(Camera, StandardViewsLookAlongTheirAxes) {
  Camera c;
  c.set_view(StandardView::top);
  glm::dvec3 dir = glm::normalize(c.target - c.eye());
  EXPECT_NEAR(dir.y, -1.0, 1e-12);
  c.set_view(StandardView::front);
  dir = glm::normalize(c.target - c.eye());
  EXPECT_NEAR(dir.z, -1.0, 1e-12);
  EXPECT_NEAR(c.up().y, 1.0, 1e-12);
}

TEST(Camera, OrbitKeepsDistancePanMovesTargetZoomScales) {
  Camera c;
  c.distance = 10;
  glm::dvec3 t = c.target;
  c.orbit(0.3, 0.2);
  EXPECT_NEAR(glm::length(c.eye() - c.target), 10.0, 1e-9);
  c.pan(0.5, 0.0);
  EXPECT_GT(glm::length(c.target - t), 0.1);
  c.zoom(2.0);
  EXPECT_NEAR(c.distance, 5.0, 1e-12);
}
