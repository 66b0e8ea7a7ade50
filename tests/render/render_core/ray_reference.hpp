#pragma once
// CPU side of the impostor exactness tests, in double precision: the ray a pixel centre casts
// (as common/impostor.glsl builds it), the view depth a depth-buffer value stands for, and a
// comparison of a GPU frame with a per-pixel reference that tells the silhouette (where float
// rounding may flip a pixel) from the interior (where nothing may differ).
#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "tessera/core/image.hpp"
#include "tessera/render/renderer.hpp"

namespace tessera::test {

struct PixelRay {
  glm::dvec3 origin, dir;  // batch coordinates (relative to the batch origin), dir unit length
};

/// The ray through the centre of pixel (x, y) (rows top first) of frame f for a batch at `origin`:
/// from the eye (perspective) or along -z from the eye plane (orthographic).
inline PixelRay pixel_ray(const render::FrameView& f, const glm::dvec3& origin, int x, int y) {
  const glm::dvec2 ndc((x + 0.5) / f.size.x * 2.0 - 1.0, 1.0 - (y + 0.5) / f.size.y * 2.0);
  const glm::dvec4 near_h = glm::inverse(f.proj) * glm::dvec4(ndc, -1.0, 1.0);
  const glm::dvec3 near_p = glm::dvec3(near_h) / near_h.w;
  const glm::dvec3 o_view = f.orthographic ? glm::dvec3(near_p.x, near_p.y, 0.0) : glm::dvec3(0.0);
  const glm::dvec3 d_view = f.orthographic ? glm::dvec3(0, 0, -1) : glm::normalize(near_p);
  const glm::dmat4 to_batch = glm::inverse(f.view * glm::translate(glm::dmat4(1.0), origin));
  return {glm::dvec3(to_batch * glm::dvec4(o_view, 1.0)), glm::normalize(glm::dmat3(to_batch) * d_view)};
}

/// View-space z of a batch point.
inline double view_z(const render::FrameView& f, const glm::dvec3& origin, const glm::dvec3& p) {
  return (f.view * glm::translate(glm::dmat4(1.0), origin) * glm::dvec4(p, 1.0)).z;
}

/// View-space z that window depth `depth` (default depth range) of pixel (x, y) stands for.
inline double view_z_of_depth(const render::FrameView& f, int x, int y, double depth) {
  const glm::dvec2 ndc((x + 0.5) / f.size.x * 2.0 - 1.0, 1.0 - (y + 0.5) / f.size.y * 2.0);
  const glm::dvec4 p = glm::inverse(f.proj) * glm::dvec4(ndc, 2.0 * depth - 1.0, 1.0);
  return p.z / p.w;
}

/// What the reference says of one pixel: covered (with its view z) or not.
struct ReferencePixel {
  bool covered = false;
  double z = 0.0;   // view space, when covered
  glm::dvec3 hit{};  // batch coordinates, when covered
};

struct Comparison {
  int covered = 0;              // reference pixels covered
  int silhouette = 0;           // pixels next to a coverage edge or a depth jump of the reference
  int wrong_interior = 0;       // coverage differs away from the silhouette: a real error
  int wrong_silhouette = 0;     // coverage differs on the silhouette: rounding at the edge
  int compared_depths = 0;
  double max_depth_error = 0;   // |GPU - reference| view z over interior pixels both cover
  std::vector<ReferencePixel> reference;  // per pixel, top row first
};

/// Compares GPU depth (1 where nothing was drawn) with the reference per pixel. A depth jump
/// larger than `jump` between neighbours (one patch ends, another shows behind) counts as
/// silhouette too.
inline Comparison compare_with_reference(const render::FrameView& f, const std::vector<float>& depth,
                                         const std::function<ReferencePixel(int, int)>& reference, double jump) {
  const int w = f.size.x, h = f.size.y;
  Comparison c;
  c.reference.resize(std::size_t(w) * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) c.reference[std::size_t(y) * w + x] = reference(x, y);
  auto at = [&](int x, int y) -> const ReferencePixel& { return c.reference[std::size_t(y) * w + x]; };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const ReferencePixel& r = at(x, y);
      bool edge = false;
      for (auto [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
        const int nx = std::clamp(x + dx, 0, w - 1), ny = std::clamp(y + dy, 0, h - 1);
        const ReferencePixel& n = at(nx, ny);
        edge = edge || n.covered != r.covered || (r.covered && std::abs(n.z - r.z) > jump);
      }
      const double d = depth[std::size_t(y) * w + x];
      const bool gpu = d < 1.0;
      c.covered += r.covered;
      c.silhouette += edge;
      if (gpu != r.covered) (edge ? c.wrong_silhouette : c.wrong_interior)++;
      if (gpu && r.covered && !edge) {
        c.max_depth_error = std::max(c.max_depth_error, std::abs(view_z_of_depth(f, x, y, d) - r.z));
        ++c.compared_depths;
      }
    }
  return c;
}

/// Real roots of g on [t0, t1]: sign changes over `steps` samples, each refined by bisection to
/// double precision. Grazing double roots (no sign change) are missed; they sit on silhouettes.
inline std::vector<double> bracketed_roots(const std::function<double(double)>& g, double t0, double t1, int steps) {
  std::vector<double> roots;
  double a = t0, ga = g(a);
  for (int i = 1; i <= steps; ++i) {
    double b = t0 + (t1 - t0) * i / steps, gb = g(b);
    if (ga == 0.0) roots.push_back(a);
    else if (ga * gb < 0.0) {
      double lo = a, hi = b, glo = ga;
      for (int k = 0; k < 80 && hi - lo > 1e-15 * std::max(1.0, std::abs(hi)); ++k) {
        const double mid = 0.5 * (lo + hi), gm = g(mid);
        if ((gm < 0.0) == (glo < 0.0)) lo = mid, glo = gm;
        else hi = mid;
      }
      roots.push_back(0.5 * (lo + hi));
    }
    a = b, ga = gb;
  }
  return roots;
}

/// The nearer and farther intersections of a ray with a sphere, if any.
inline std::optional<std::pair<double, double>> ray_sphere(const PixelRay& ray, const glm::dvec3& c, double r) {
  const glm::dvec3 oc = c - ray.origin;
  const double b = glm::dot(oc, ray.dir);
  const glm::dvec3 q = oc - b * ray.dir;
  const double h = r * r - glm::dot(q, q);
  if (h < 0.0) return std::nullopt;
  return std::pair{b - std::sqrt(h), b + std::sqrt(h)};
}

}  // namespace tessera::test
