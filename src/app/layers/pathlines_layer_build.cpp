// The pathlines layer's batches: tubes of cylinders with spheres at the joints (the ray-cast
// impostors of the atoms), coloured per vertex by time, speed and direction (Fig. 3.28); in
// clustered mode the cluster spheres and the Bézier edges, yellow to blue along their direction,
// radius by weight (Figs. 3.30–3.32).
#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

#include "tessera/app/layers/pathline_colors.hpp"
#include "tessera/app/layers/pathlines_layer.hpp"
#include "tessera/app/molecule_document.hpp"

namespace tessera::app {

namespace {

Rgba pack(const glm::vec3& c) { return pack_rgbaf(c.x, c.y, c.z); }
glm::vec3 unpack(Rgba c) { return glm::vec3(red(c), green(c), blue(c)) / 255.0f; }

// Speed at each vertex, Å/ps: central differences, one-sided at the ends.
std::vector<double> speeds(const std::vector<glm::vec3>& p, double dt_ps) {
  std::vector<double> v(p.size(), 0.0);
  if (p.size() < 2 || !(dt_ps > 0)) return v;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::size_t a = i == 0 ? 0 : i - 1, b = std::min(i + 1, p.size() - 1);
    v[i] = double(glm::distance(p[a], p[b])) / (double(b - a) * dt_ps);
  }
  return v;
}

}  // namespace

bool plausible_bezier(const std::array<glm::dvec3, 4>& b) {
  for (const auto& p : b)
    if (!std::isfinite(p.x + p.y + p.z)) return false;
  // A curve fitted through path vertices between two clusters keeps its inner control points
  // within a few chords of its ends; the fit has been seen to diverge (control points 1e8 Å away).
  const double reach = 4.0 * glm::distance(b[0], b[3]) + 4.0;
  return glm::distance(b[1], b[0]) <= reach && glm::distance(b[2], b[3]) <= reach;
}

void PathlinesLayer::add_tubes(LayerBatches& out, const std::vector<std::vector<glm::vec3>>& paths, float radius) const {
  const glm::dvec3 o = doc_.origin();
  SphereData& s = out.spheres.emplace_back();
  CylinderData& c = out.cylinders.emplace_back();
  s.origin = c.origin = o;
  const double last = result_ && result_->frames > 1 ? double(result_->frames - 1) : 1.0;
  const double dt = result_ ? result_->frame_dt_ps : 0.0;
  const glm::vec3 flat = unpack(rep_.path_color);
  std::vector<Rgba> colors;
  for (std::size_t k = 0; k < paths.size() && k < paths_.size(); ++k) {
    const auto& p = paths[k];
    const std::size_t first = paths_[k]->path_first_frame;
    const std::vector<double> v = rep_.color_speed ? speeds(p, dt) : std::vector<double>(p.size(), 0.0);
    colors.resize(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double frame = double(first + i);
      glm::vec3 col = rep_.color_time ? pathline_time_color(frame / last) : flat;
      if (rep_.color_speed) col = desaturate(col, speed_saturation(v[i], rep_.fast_speed));
      // The ramp repeats every ramp_frames frames, so its length in space follows the local speed.
      if (rep_.color_direction) col *= float(direction_luminance((frame - ramp_offset_frames_) / rep_.ramp_frames));
      colors[i] = pack(col);
    }
    for (std::size_t i = 0; i < p.size(); ++i) {
      s.center_radius.push_back(glm::vec4(glm::vec3(glm::dvec3(p[i]) - o), radius));
      s.colors.push_back(colors[i]);
      if (i + 1 == p.size()) break;
      c.start_radius.push_back(glm::vec4(glm::vec3(glm::dvec3(p[i]) - o), radius));
      c.end.push_back(glm::vec3(glm::dvec3(p[i + 1]) - o));
      c.colors.push_back(colors[i]);
      c.colors.push_back(colors[i + 1]);
    }
  }
}

void PathlinesLayer::add_clusters(LayerBatches& out, const mol::PathlineClusterResult& cr) const {
  const glm::dvec3 o = doc_.origin();
  SphereData& s = out.spheres.emplace_back();
  CylinderData& c = out.cylinders.emplace_back();
  s.origin = c.origin = o;
  for (const auto& cl : cr.clusters) {
    // Helpers gather the path ends along the ROI's border, so their covering spheres are large
    // and would hide the principal paths: drawn smaller (helper_scale), slow clusters as computed.
    const double r = std::max(cl.helper ? rep_.helper_scale * cl.radius : cl.radius, 0.05);
    s.center_radius.push_back(glm::vec4(glm::vec3(cl.centre - o), float(r)));
    s.colors.push_back(cl.helper ? rep_.helper_cluster_color : rep_.slow_cluster_color);
  }
  const int n = std::max(2, rep_.edge_samples);
  for (const auto& fitted : cr.edges) {
    mol::PathEdge e = fitted;
    if (!plausible_bezier(e.bezier)) e.bezier = {e.bezier[0], e.bezier[0] + (e.bezier[3] - e.bezier[0]) / 3.0,
                                                  e.bezier[0] + 2.0 * (e.bezier[3] - e.bezier[0]) / 3.0, e.bezier[3]};
    // Area of the tube's section in proportion to the weight.
    const float r = float(rep_.edge_radius * std::sqrt(double(std::max<std::size_t>(e.weight, 1))));
    glm::dvec3 prev = mol::bezier_point(e.bezier, 0.0);
    Rgba prev_color = pack(edge_direction_color(0.0));
    s.center_radius.push_back(glm::vec4(glm::vec3(prev - o), r));
    s.colors.push_back(prev_color);
    for (int j = 1; j <= n; ++j) {
      const double t = double(j) / n;
      const glm::dvec3 q = mol::bezier_point(e.bezier, t);
      const Rgba col = pack(edge_direction_color(t));
      c.start_radius.push_back(glm::vec4(glm::vec3(prev - o), r));
      c.end.push_back(glm::vec3(q - o));
      c.colors.push_back(prev_color);
      c.colors.push_back(col);
      s.center_radius.push_back(glm::vec4(glm::vec3(q - o), r));
      s.colors.push_back(col);
      prev = q;
      prev_color = col;
    }
  }
}

void PathlinesLayer::build(LayerBatches& out) {
  // Nothing drives jobs here (a headless render, a test): the requested extraction runs now.
  if (requested_ && !task_) {
    try {
      extract_now();
    } catch (const Error& e) {
      stats_.status = Status::error(e.code(), e.what());
    }
  }
  if (paths_.empty()) return;
  const float radius = float(rep_.tube_radius);
  if (rep_.mode == PathlineMode::direct) {
    add_tubes(out, require_smoothed(), radius);
    return;
  }
  const mol::PathlineClusterResult& cr = require_clusters();
  if (rep_.show_paths) add_tubes(out, cr.smoothed, 0.4f * radius);
  add_clusters(out, cr);
}

}  // namespace tessera::app
