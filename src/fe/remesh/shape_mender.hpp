#pragma once
// Private to src/fe/remesh (namespace mend): the shape repair's working parts (shape_repair.hpp says what it does).
// PartGeometry is where nodes may go; Mender scores the elements, moves nodes
// (shape_mender.cpp) and changes the elements round the bad ones (shape_mender_topology.cpp).
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <unordered_map>
#include <vector>

#include "segment_grid.hpp"
#include "tessera/core/triangle_bvh.hpp"
#include "tessera/fe/features/features.hpp"
#include "tessera/fe/remesh/shape_repair.hpp"

namespace tessera::fe::mend {

using Face = std::array<std::int32_t, 4>;

inline std::uint64_t edge_key(std::int32_t a, std::int32_t b) {
  return (std::uint64_t(std::uint32_t(std::min(a, b))) << 32) | std::uint32_t(std::max(a, b));
}

/// The face's area vector (twice its area along its normal), Newell's sum.
glm::dvec3 newell_normal(const QuadMesh& mesh, const Face& f);

// Where the nodes may go: the original part's surface, boundary and creases.
class PartGeometry {
 public:
  // sliver_width (model units): triangles narrower with an angle under 10 deg mark no crease.
  PartGeometry(const FeModel& model, std::span<const std::int32_t> shells, double feature_angle, double sliver_width = 0.0);
  /// The nearest point of the part within `reach` (none beyond).
  std::optional<glm::dvec3> on_surface(const glm::dvec3& p, double reach) const;
  bool has_surface() const { return bvh_.has_value(); }
  const SegmentGrid& rim() const { return rim_; }
  const SegmentGrid& creases() const { return creases_; }

 private:
  std::vector<glm::dvec3> positions_;
  std::vector<std::uint32_t> tris_;
  std::optional<TriangleBvh> bvh_;
  SegmentGrid rim_, creases_;
};

/// repair_shapes (shape_repair.hpp) against a part whose geometry is built already.
ShapeRepairResult repair_shapes(QuadMesh& mesh, const PartGeometry& part, double size, const ShapeRepairParams& params);

// The mending itself: element scores, the node moves and the element changes.
class Mender {
 public:
  Mender(QuadMesh& mesh, const PartGeometry& part, const ShapeRepairParams& params, double size);

  struct Eval {
    double score = 0;  // degrees inside the angle limits (negative: outside)
    double warping = 0;
  };

  Eval evaluate(int f) const { return evaluate(mesh_.faces[std::size_t(f)], ref_[std::size_t(f)]); }

  Eval evaluate(const Face& f, const glm::dvec3& ref) const;

  int out_of_range() const;

  std::size_t evaluations() const { return evaluations_; }  // element shapes measured: the mending's work

  // Node moves round the elements out of range until they stop helping; returns nodes moved.
  int move_nodes();

  // Boundary edges that cut across a bulge of the part's boundary (a hole not much wider than an
  // element, a rim edge's chord) by more than `reach`: a node goes onto the boundary point
  // nearest the edge's middle, the element beside it then a quad (a triangle's) or split in two
  // along its best diagonal (a quad's pentagon), and the nodes round it move to mend the shapes.
  // Kept where the elements there end no worse than before (or within the limits). Returns the
  // nodes added.
  int refine_rim(double reach);

  // Elements at the boundary that lie off the part (over a hole about an element wide, which the
  // volume's grid cannot resolve): their middle farther than `reach` from the part. Each goes,
  // its nodes onto the part's boundary and the nodes round them moved to mend the shapes; kept
  // where the elements there end no worse than before (or within the limits). Returns how many went.
  int trim_overhangs(double reach);

  // Splits pairs of elements anew where one is out of range; returns the pairs changed.
  int resplit();

  // Two triangles, side by side or with up to two quads beside them, none across a crease: the
  // polygon of the set split into quads where moving the nodes round it (boundary nodes along
  // the boundary) brings the quads within the limits and leaves every element there within
  // them (or no worse). shape_mender_merge.cpp. Returns the triangle pairs made quads.
  int merge_triangles();

 private:
  std::unordered_map<std::uint64_t, int> edge_uses() const;

  void remove_face(int f);

  struct Snapshot {
    std::vector<glm::dvec3> nodes, origin, ref;
    std::vector<Face> faces;
    std::vector<NodeRole> roles;
    std::vector<double> warp_limit;
  };
  Snapshot snapshot() const { return {mesh_.nodes, origin_, ref_, mesh_.faces, roles_, warp_limit_}; }
  void restore(const Snapshot& s);

  // The nodes within `rings` element rings of `seeds`.
  std::vector<std::int32_t> nodes_round(std::vector<std::int32_t> seeds, int rings) const;

  // The worst score of the elements at `nodes`.
  double worst_at(const std::vector<std::int32_t>& nodes) const;

  // A node at `point` on the edge after corner k of face f (a boundary edge): the triangle a
  // quad, the quad a pentagon split along its best diagonal. False where no split is possible.
  bool insert_rim_node(int f, int k, const glm::dvec3& point);

  struct Local {
    double worst = 1e9;
    double deficit = 0;
    bool ok = true;
  };

  void index_faces();

  // The elements at v: the worst score, how far all fall short of a margin, and the warping kept.
  Local local(std::int32_t v) const;

  static bool better(const Local& a, const Local& b);

  // The point x where node v's role lets it be: on the part, its boundary or crease.
  std::optional<glm::dvec3> constrain(std::int32_t v, const glm::dvec3& x) const;

  // Directions node v may move in: along its line, or in its tangent plane.
  std::vector<glm::dvec3> directions(std::int32_t v) const;

  // Pattern search for node v: the shape-ideal spots first, then steps halving from a quarter
  // element. Returns whether v moved.
  bool optimize(std::int32_t v);

  // A quad's flat corner on the rim, the corner's node in no other element: the quad without it
  // is a triangle whose new edge stays within a quarter element of the rim. Returns the corner
  // and the triangle's score where that is better than the quad's.
  std::optional<std::pair<int, double>> drop_rim_node(int f) const;

  // The polygon of faces a and b round their shared edge u-v (a runs u -> v), in a's orientation;
  // empty if the two share more than that edge.
  static std::vector<std::int32_t> polygon(const Face& a, const Face& b, std::int32_t u, std::int32_t v);

  // Each split of polygon `poly` (4..6 corners) along one diagonal into a triangle or quad and a
  // triangle or quad; the first face ends on the diagonal's second corner after starting on its first.
  template <class Fn>
  static void for_each_split(const std::vector<std::int32_t>& poly, Fn&& fn) {
    const int n = int(poly.size());
    for (int i = 0; i < n; ++i)
      for (int j = i + 2; j < n; ++j) {
        if (i == 0 && j == n - 1) continue;
        const int sa = j - i + 1, sb = n - (j - i) + 1;
        if (sa < 3 || sa > 4 || sb < 3 || sb > 4) continue;
        Face a{-1, -1, -1, -1}, b{-1, -1, -1, -1};
        for (int k = 0; k < sa; ++k) a[std::size_t(k)] = poly[std::size_t(i + k)];
        for (int k = 0; k < sb; ++k) b[std::size_t(k)] = poly[std::size_t((j + k) % n)];
        fn(a, b);
      }
  }

  QuadMesh& mesh_;
  const PartGeometry& part_;
  ShapeRepairParams p_;
  double size_;
  std::vector<glm::dvec3> origin_;
  std::vector<NodeRole> roles_;
  std::vector<glm::dvec3> ref_;      // each element's orientation at the start
  std::vector<double> warp_limit_;   // how far a move may warp each element
  std::vector<std::vector<int>> faces_at_;
  mutable std::size_t evaluations_ = 0;
};

}  // namespace tessera::fe::mend
