#pragma once
// Where a node may go while a repair tool moves it (thesis §2.3.2): nodes on smooth regions stay
// on the original surface (the mesh as it was when the constraint was built), nodes on a feature
// or boundary line move only along that original polyline, corners stay where they are.
// Relaxation projects after every accepted step; remeshing and hole filling reuse it.
//
// The original surface is kept in an Embree BVH (core/triangle_bvh.hpp) to find the nearest
// triangle; the projection itself is then computed in double on the original triangle or line
// segment, so a node placed on its constraint lies on it to rounding error.
#include <cstdint>
#include <glm/glm.hpp>
#include <limits>
#include <memory>
#include <span>
#include <vector>

#include "tessera/core/triangle_bvh.hpp"
#include "tessera/fe/features/features.hpp"
#include "tessera/fe/model/model.hpp"

namespace tessera::fe {

enum class ConstraintKind : std::uint8_t {
  fixed,    // corner, or a feature node whose line is unknown: does not move
  surface,  // free node: on the original surface
  line,     // feature or boundary node: on its original feature polyline
};
const char* to_string(ConstraintKind kind);

class SurfaceConstraint {
 public:
  /// Constrains `nodes` (model node indices) by their roles in `features` (computed on `model`).
  /// The original surface is the triangulation of `surface_shells` (empty: every shell) whose
  /// corners are finite and which have a non-zero area. \pre features.node_roles has one entry per node.
  SurfaceConstraint(const FeModel& model, const FeatureResult& features, std::span<const std::int32_t> nodes,
                    std::span<const std::int32_t> surface_shells = {});
  ~SurfaceConstraint();
  SurfaceConstraint(const SurfaceConstraint&) = delete;
  SurfaceConstraint& operator=(const SurfaceConstraint&) = delete;

  std::size_t size() const { return nodes_.size(); }
  std::int32_t node(std::size_t i) const { return nodes_[i]; }
  ConstraintKind kind(std::size_t i) const { return kinds_[i]; }
  glm::dvec3 original_position(std::size_t i) const { return original_[i]; }

  /// The admissible point nearest to `p` for the i-th node; when `velocity` is given, removes the
  /// part of it that leaves the constraint (normal part on the surface, all but the line direction
  /// on a line, all of it when fixed). Updates the node's search hint, so calls for different i may
  /// run concurrently, calls for the same i may not. Deterministic for a given sequence of calls.
  glm::dvec3 project(std::size_t i, const glm::dvec3& p, glm::dvec3* velocity = nullptr);

  /// Distance from `p` to the original surface; infinity when it has no triangle within `within`
  /// (a small bound makes the query much cheaper).
  double surface_distance(const glm::dvec3& p, double within = std::numeric_limits<double>::infinity()) const;
  /// Distance from `p` to the original line of the i-th node (line nodes), else 0.
  double line_distance(std::size_t i, const glm::dvec3& p) const;
  std::size_t surface_triangle_count() const { return tri_.size() / 3; }
  /// The original-surface triangle the i-th node was last projected onto; -1 unless kind surface.
  std::int32_t surface_hint(std::size_t i) const { return kinds_[i] == ConstraintKind::surface ? hint_[i] : -1; }
  /// Distance from `p` to original-surface triangle t.
  double triangle_distance(std::int32_t t, const glm::dvec3& p) const {
    return glm::length(closest_on_surface_triangle(std::uint32_t(t), p) - p);
  }
  /// The triangle across edge k (corner k -> k+1) of triangle t, -1 at a border or a T-joint.
  std::int32_t triangle_neighbour(std::int32_t t, int k) const { return tri_adjacent_[3 * std::size_t(t) + std::size_t(k)]; }

  struct Line {
    std::vector<std::int32_t> nodes;  // the feature line's walk (model node indices)
    std::vector<glm::dvec3> points;   // their original positions
    bool closed = false;              // first node == last node
  };
  /// The feature lines the line nodes slide along (FeatureResult::feature_lines, as they were).
  const std::vector<Line>& lines() const { return lines_; }

 private:
  glm::dvec3 project_surface(std::size_t i, const glm::dvec3& p, glm::dvec3* velocity);
  glm::dvec3 project_line(std::size_t i, const glm::dvec3& p, glm::dvec3* velocity);
  glm::dvec3 closest_on_surface_triangle(std::uint32_t t, const glm::dvec3& p) const;
  bool strictly_inside(std::uint32_t t, const glm::dvec3& q) const;
  void project_tangent(std::uint32_t t, const glm::dvec3& p, const glm::dvec3& best, glm::dvec3* velocity) const;
  std::vector<std::int32_t> build_patches(const FeModel& model, const FeatureResult& features, std::span<const std::int32_t> shells,
                                          std::span<const std::int32_t> tri_shell, std::span<const std::int32_t> surface_node);

  std::vector<std::int32_t> nodes_;
  std::vector<ConstraintKind> kinds_;
  std::vector<glm::dvec3> original_;
  std::vector<std::int32_t> line_of_;  // line index per constrained node (-1 unless kind line)
  std::vector<std::int32_t> line_vertex_;  // the node's own vertex in that line's walk
  std::vector<std::int32_t> hint_;     // last triangle per surface node
  std::vector<std::int32_t> patch_of_;  // smooth patch per constrained node (-1 unless kind surface)
  std::vector<std::int32_t> tri_patch_;   // smooth patch of each surface triangle
  std::vector<std::uint8_t> tri_border_;  // bit k: triangle edge k -> k+1 lies on a feature edge
  std::vector<std::int32_t> tri_adjacent_;  // 3 per triangle: the triangle across each edge, or -1
  std::vector<Line> lines_;
  std::vector<glm::dvec3> surface_points_;  // original positions of every model node (triangle corners)
  std::vector<std::uint32_t> tri_;
  std::unique_ptr<TriangleBvh> bvh_;
  double interior_reach_ = 0;  // off the last triangle by at most this (1% of a mean edge): no search
};

}  // namespace tessera::fe
