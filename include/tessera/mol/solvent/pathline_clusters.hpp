#pragma once
// Clustering of solvent pathlines into principal paths (thesis §3.6.2, Figs. 3.30–3.32).
// Vertices slower than a threshold form runs; each run is a cluster base, a sphere at the run's
// mean position whose radius covers `coverage` (90 %) of the run's vertices. Overlapping bases
// merge into clusters. Helper clusters sit at each path end and merge by distance. Every path
// segment between two consecutive clusters it visits is a directed edge; edges between the same
// ordered pair are grouped, their count is the edge's weight (weight-1 edges optionally dropped).
// Each grouped edge is a cubic Bézier curve fitted through the vertices of its segments, its inner
// control points pushed apart from the other curves by distance and weight (Fig. 3.32).
//
// Pure data in, pure data out: the layer re-clusters on every parameter change (< 50 ms for
// 1,000 paths), the CLI writes the result as JSON and a PyMOL script.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/ext/vector_double3.hpp>

#include "tessera/core/params.hpp"
#include "tessera/core/progress.hpp"
#include "tessera/core/status.hpp"

namespace tessera::mol {

struct PathlineClusterParams {
  int smooth_half_width = 2;         // points: cos² smoothing before clustering (0 = raw paths)
  double slow_speed = 1.2;           // Å/ps: vertices slower than this form cluster bases (docs/pathlines.md: TEM-1)
  std::size_t min_run = 15;          // vertices: shorter slow runs form no cluster base (3 ps at 0.2 ps frames)
  double coverage = 0.9;             // fraction of a run's vertices its sphere covers (thesis: 90 %)
  double helper_merge_distance = 3.0;  // Å: helper clusters at path ends closer than this merge
  bool drop_single_edges = false;    // remove edges of weight 1 (thesis: optional)
  double separation = 1.0;           // Å: strength of the push between inner control points (0 = off)
};

inline const FieldTable<PathlineClusterParams> pathline_cluster_fields{
    "pathline_clusters", "Pathline clustering into principal paths (thesis §3.6.2, Figs. 3.30–3.32)", {
        field<&PathlineClusterParams::smooth_half_width>("smooth_half_width", range(0, 100), "points", "cos² smoothing half-width before clustering").alias("--smooth"),
        field<&PathlineClusterParams::slow_speed>("slow_speed", range(0.0, 1000.0), "Å/ps", "vertices slower than this form cluster bases"),
        field<&PathlineClusterParams::min_run>("min_run", range(1, 100000), "vertices", "shortest slow run that forms a cluster base"),
        field<&PathlineClusterParams::coverage>("coverage", range(0.1, 1.0), "", "fraction of a run's vertices its sphere covers"),
        field<&PathlineClusterParams::helper_merge_distance>("helper_merge_distance", range(0.0, 1000.0), "Å", "helper clusters at path ends closer than this merge"),
        field<&PathlineClusterParams::drop_single_edges>("drop_single_edges", "", "remove edges of weight 1"),
        field<&PathlineClusterParams::separation>("separation", range(0.0, 100.0), "Å", "push between the inner control points of neighbouring edges"),
    }};

/// One pathline as the clustering sees it: unwrapped positions at a constant frame spacing.
struct PathlineInput {
  std::span<const glm::vec3> positions;  // Å
  std::size_t first_frame = 0;           // frame of positions[0]
};

struct PathCluster {
  glm::dvec3 centre{0.0};     // Å
  double radius = 0.0;        // Å
  std::size_t vertex_count = 0;  // path vertices assigned to it
  std::size_t path_count = 0;    // distinct paths with a vertex in it
  bool helper = false;        // a merged group of path ends, not a slow region
};

struct PathEdge {
  std::uint32_t from = 0, to = 0;     // cluster indices, direction of motion
  std::size_t weight = 0;             // path segments grouped in this edge
  std::array<glm::dvec3, 4> bezier{}; // cubic Bézier control points (Å), bezier[0] at `from`, bezier[3] at `to`
};

struct PathlineClusterResult {
  std::vector<PathCluster> clusters;       // slow clusters first, then helpers
  std::vector<PathEdge> edges;             // after weight-1 removal when asked
  std::vector<std::vector<glm::vec3>> smoothed;      // per input path, the smoothed positions
  std::vector<std::vector<std::int32_t>> vertex_cluster;  // per path per vertex: cluster or -1
  std::size_t slow_vertices = 0;           // vertices below slow_speed
  std::size_t dropped_edges = 0;           // weight-1 edges removed
  std::size_t segment_count = 0;           // path segments between two distinct clusters (before removal)
  Status status;
};

/// Clusters `paths` (frame spacing dt_ps > 0) into slow regions, helpers and weighted edges.
PathlineClusterResult cluster_pathlines(std::span<const PathlineInput> paths, double dt_ps,
                                        const PathlineClusterParams& params = {},
                                        Progress& progress = Progress::none());

/// The cubic Bézier from p0 to p3 whose inner control points fit the points of `segments`:
/// linear least squares with chord-length parameters, then Levenberg–Marquardt on the distances
/// to the curve (parameters re-projected onto it each step; a step only when it lowers them).
/// The inner control points always lie in the bounding box of the segments' points and p0, p3,
/// grown by the chord |p3 − p0| on every side; with nothing to fit (every point at an end), or
/// when no fit stays in that box, the straight line (thirds).
std::array<glm::dvec3, 4> fit_bezier(const glm::dvec3& p0, const glm::dvec3& p3,
                                     std::span<const std::span<const glm::dvec3>> segments);

/// A point on the cubic Bézier curve `b` at t in [0, 1].
glm::dvec3 bezier_point(const std::array<glm::dvec3, 4>& b, double t);

}  // namespace tessera::mol
