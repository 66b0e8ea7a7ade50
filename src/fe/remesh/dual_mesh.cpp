#include "tessera/fe/remesh/dual_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <unordered_map>

#include "dual_rim.hpp"
#include "tessera/fe/remesh/cube_polygons.hpp"
#include "tessera/fe/quality/quality_metrics.hpp"

namespace tessera::fe {

namespace {

glm::ivec3 corner_offset(int c) { return {c & 1, (c >> 1) & 1, (c >> 2) & 1}; }

// Calls f(voxel) for every voxel of the stored blocks, block by block in the volume's order.
template <class F>
void for_each_stored_voxel(const std::vector<glm::ivec3>& blocks, Progress& progress, F f) {
  for (std::size_t bi = 0; bi < blocks.size(); ++bi) {
    if (bi % 64 == 0) progress.check();
    for (int z = 0; z < DistanceVolume::kBlock; ++z)
      for (int y = 0; y < DistanceVolume::kBlock; ++y)
        for (int x = 0; x < DistanceVolume::kBlock; ++x) f(blocks[bi] + glm::ivec3(x, y, z));
  }
}

// The cubes' nodes: for each cube with a piece, the node of each of its edges.
struct CubeNodes {
  std::array<std::int32_t, 12> node_of_edge;
};

}  // namespace

std::vector<std::array<std::int32_t, 2>> boundary_edges(const QuadMesh& mesh) {
  std::map<std::pair<std::int32_t, std::int32_t>, int> uses;
  for (const auto& f : mesh.faces) {
    const int n = f[3] < 0 ? 3 : 4;
    for (int k = 0; k < n; ++k) {
      const std::int32_t a = f[std::size_t(k)], b = f[std::size_t((k + 1) % n)];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  }
  std::vector<std::array<std::int32_t, 2>> out;
  for (const auto& [e, n] : uses)
    if (n == 1) out.push_back({e.first, e.second});
  return out;
}

DualMeshResult extract_dual_mesh(const DistanceVolume& vol, Progress& progress, bool keep_strips) {
  DualMeshResult out;
  QuadMesh& mesh = out.mesh;
  // A distance changes by at most the voxel size between neighbouring voxels, so a sign change
  // with more than that between its values is no crossing of the surface: it is the seam where
  // two pieces of the part that are oriented against each other (a deck's separate sheets) meet
  // in the volume.
  const double most = 1.1 * vol.voxel_size();
  const auto seam = [most](double a, double b) { return std::abs(a) + std::abs(b) > most; };
  std::unordered_map<std::uint64_t, CubeNodes> cubes;
  std::vector<glm::ivec3> cube_of_node;
  // 1. A node per piece of each valid cube with a sign change.
  const std::vector<glm::ivec3> blocks = vol.blocks();
  for_each_stored_voxel(blocks, progress, [&](const glm::ivec3& c) {
    std::array<double, 8> v{};
    bool ok = true, neg = false, pos = false;
    for (int k = 0; k < 8 && ok; ++k) {
      const auto d = vol.distance(c + corner_offset(k));
      if (!d) ok = false;
      else v[std::size_t(k)] = *d, neg |= *d < 0, pos |= !(*d < 0);
    }
    if (!ok || !neg || !pos) return;
    const CubePolygons pieces = cube_polygons(v);
    if (pieces.count == 0) return;
    CubeNodes cn;
    cn.node_of_edge.fill(-1);
    std::array<glm::dvec3, 4> sum{};
    std::array<int, 4> count{};
    for (int e = 0; e < 12; ++e) {
      const int p = pieces.piece[std::size_t(e)];
      if (p < 0) continue;
      const int c0 = kCubeEdges[std::size_t(e)][0], c1 = kCubeEdges[std::size_t(e)][1];
      const double v0 = v[std::size_t(c0)], v1 = v[std::size_t(c1)];
      if (seam(v0, v1)) continue;
      const double t = v0 / (v0 - v1);
      sum[std::size_t(p)] += glm::mix(vol.position(c + corner_offset(c0)), vol.position(c + corner_offset(c1)), t);
      ++count[std::size_t(p)];
    }
    const std::int32_t first = std::int32_t(mesh.nodes.size());
    for (int p = 0; p < pieces.count; ++p) {
      mesh.nodes.push_back(count[std::size_t(p)] ? sum[std::size_t(p)] / double(count[std::size_t(p)]) : vol.position(c) + 0.5 * vol.voxel_size());
      cube_of_node.push_back(c);
    }
    for (int e = 0; e < 12; ++e)
      if (pieces.piece[std::size_t(e)] >= 0) cn.node_of_edge[std::size_t(e)] = first + pieces.piece[std::size_t(e)];
    cubes.emplace(cell_key(c), cn);
    ++out.cubes;
  });
  // 2. A quad round each grid edge with a sign change whose four cubes all have a node for it.
  // Edge from voxel g along axis a; the cubes round it are g - (offsets in the other two axes).
  auto node_for = [&](const glm::ivec3& cube, int local_edge) -> std::int32_t {
    const auto it = cubes.find(cell_key(cube));
    return it == cubes.end() ? -1 : it->second.node_of_edge[std::size_t(local_edge)];
  };
  for_each_stored_voxel(blocks, progress, [&](const glm::ivec3& g) {
    const auto d0 = vol.distance(g);
    if (!d0) return;
    for (int axis = 0; axis < 3; ++axis) {
      glm::ivec3 step(0);
      step[axis] = 1;
      const auto d1 = vol.distance(g + step);
      if (!d1 || ((*d0 < 0) == (*d1 < 0)) || seam(*d0, *d1)) continue;
      // The other two axes u, w with (axis, u, w) right-handed; cubes at offsets (du, dw) in {-1, 0}^2.
      const int u = (axis + 1) % 3, w = (axis + 2) % 3;
      std::array<std::int32_t, 4> q{};
      bool ok = true;
      const std::array<std::array<int, 2>, 4> round{{{-1, -1}, {0, -1}, {0, 0}, {-1, 0}}};  // counter-clockwise about +axis
      for (int k = 0; k < 4 && ok; ++k) {
        glm::ivec3 cube = g;
        cube[u] += round[std::size_t(k)][0];
        cube[w] += round[std::size_t(k)][1];
        // The edge's place in that cube: its two other coordinates relative to the cube's corner.
        const int ou = -round[std::size_t(k)][0], ow = -round[std::size_t(k)][1];
        glm::ivec3 off(0);
        off[u] = ou;
        off[w] = ow;
        const int corner = off.x + 2 * off.y + 4 * off.z;
        int local = -1;
        for (int e = 0; e < 12; ++e)
          if (kCubeEdges[std::size_t(e)][0] == corner && kCubeEdges[std::size_t(e)][1] == corner + (1 << axis)) local = e;
        q[std::size_t(k)] = local < 0 ? -1 : node_for(cube, local);
        ok = q[std::size_t(k)] >= 0;
      }
      if (!ok) continue;
      // Normals towards positive distance: along +axis when the edge runs from inside to outside.
      if (!(*d0 < 0)) std::swap(q[1], q[3]);
      mesh.faces.push_back(q);
    }
  });
  // Nodes of cubes without a quad (a piece at the rim whose edges all border an invalid cube) are
  // dropped with their cubes' faces unaffected.
  {
    std::vector<std::int32_t> used(mesh.nodes.size(), -1);
    std::vector<glm::dvec3> nodes;
    std::vector<glm::ivec3> cells;
    for (auto& f : mesh.faces)
      for (auto& v : f) {
        if (used[std::size_t(v)] < 0) used[std::size_t(v)] = std::int32_t(nodes.size()), nodes.push_back(mesh.nodes[std::size_t(v)]), cells.push_back(cube_of_node[std::size_t(v)]);
        v = used[std::size_t(v)];
      }
    mesh.nodes = std::move(nodes);
    cube_of_node = std::move(cells);
  }
  // 3. Features: a node in a cube a feature line crosses moves to the line's closest point; a
  // cube with a feature corner puts its node on the corner.
  std::vector<char> corner_used(vol.feature_corners.size(), 0);
  std::vector<std::pair<std::size_t, glm::dvec3>> feature_moves;  // applied once the corners are placed
  for (std::size_t n = 0; n < mesh.nodes.size(); ++n) {
    const glm::ivec3 c = cube_of_node[n];
    if (const std::int32_t corner = vol.corner_in_cell(c); corner >= 0 && !corner_used[std::size_t(corner)]) {
      mesh.nodes[n] = vol.feature_corners[std::size_t(corner)];
      corner_used[std::size_t(corner)] = 1;  // one node per corner (a cube may hold two pieces)
      ++out.corner_nodes;
      continue;
    }
    const auto segs = vol.features_in_cell(c);
    if (segs.empty()) continue;
    double best = std::numeric_limits<double>::infinity();
    glm::dvec3 to = mesh.nodes[n];
    for (std::uint32_t s : segs) {
      const glm::dvec3 p = closest_on_segment(mesh.nodes[n], vol.feature_segments[s][0], vol.feature_segments[s][1]);
      if (const double d = glm::length(p - mesh.nodes[n]); d < best) best = d, to = p;
    }
    feature_moves.push_back({n, to});
  }
  // A node whose line point is a corner another node took stays (two nodes on one corner fold).
  // A line along a cell face marks the cells on both sides: of two neighbours that would land on
  // one spot of the line the nearer moves, the other stays (their element would collapse).
  std::vector<std::vector<std::int32_t>> neighbours(mesh.nodes.size());
  for (const auto& f : mesh.faces)
    for (int k = 0; k < 4; ++k) neighbours[std::size_t(f[std::size_t(k)])].push_back(f[std::size_t((k + 1) % 4)]),
                                neighbours[std::size_t(f[std::size_t((k + 1) % 4)])].push_back(f[std::size_t(k)]);
  std::stable_sort(feature_moves.begin(), feature_moves.end(), [&](const auto& a, const auto& b) {
    return glm::length(a.second - mesh.nodes[a.first]) < glm::length(b.second - mesh.nodes[b.first]);
  });
  std::vector<char> moved(mesh.nodes.size(), 0);
  const double apart = 0.5 * vol.voxel_size();
  for (const auto& [n, to] : feature_moves) {
    bool on_taken = false;
    for (std::size_t ci = 0; ci < vol.feature_corners.size() && !on_taken; ++ci)
      on_taken = corner_used[ci] && glm::length(vol.feature_corners[ci] - to) < 0.25 * vol.voxel_size();
    for (std::int32_t v : neighbours[n]) on_taken = on_taken || (moved[std::size_t(v)] && glm::length(mesh.nodes[std::size_t(v)] - to) < apart);
    if (on_taken) continue;
    mesh.nodes[n] = to;
    moved[n] = 1;
    ++out.feature_nodes;
  }
  // Two lines closer together than a voxel (a narrow chamfer's creases) cross one cube, whose
  // node went to the nearer: the other takes the nearest neighbour of that node that no line
  // crosses, within 0.8 voxel, so each line has a row of nodes.
  std::vector<std::pair<std::int32_t, glm::dvec3>> second;
  for (const auto& [n, to] : feature_moves) {
    if (!moved[n]) continue;
    for (std::uint32_t s : vol.features_in_cell(cube_of_node[n])) {
      // A line another sheet joins at has its nodes paired with that sheet's by the stitch.
      if (s < vol.feature_segment_joins.size() && vol.feature_segment_joins[s]) continue;
      const auto& sg = vol.feature_segments[s];
      if (glm::length(closest_on_segment(to, sg[0], sg[1]) - to) < 0.05 * vol.voxel_size()) continue;  // the node is on it
      double best = 0.8 * vol.voxel_size();
      std::int32_t pick = -1;
      glm::dvec3 at(0.0);
      for (std::int32_t v : neighbours[n]) {
        if (moved[std::size_t(v)] || !vol.features_in_cell(cube_of_node[std::size_t(v)]).empty()) continue;
        const glm::dvec3 p = closest_on_segment(mesh.nodes[std::size_t(v)], sg[0], sg[1]);
        if (const double d = glm::length(p - mesh.nodes[std::size_t(v)]); d < best) best = d, pick = v, at = p;
      }
      if (pick >= 0) second.push_back({pick, at});
    }
  }
  std::stable_sort(second.begin(), second.end(), [&](const auto& a, const auto& b) {
    return glm::length(a.second - mesh.nodes[std::size_t(a.first)]) < glm::length(b.second - mesh.nodes[std::size_t(b.first)]);
  });
  std::vector<std::vector<std::size_t>> faces_at(second.empty() ? 0 : mesh.nodes.size());
  for (std::size_t f = 0; f < mesh.faces.size() && !second.empty(); ++f)
    for (std::int32_t v : mesh.faces[f]) faces_at[std::size_t(v)].push_back(f);
  // The elements at a node keep their corners within 15..165 degrees (it moves up to 0.6 voxel).
  const auto shapely = [&](std::int32_t v) {
    for (std::size_t f : faces_at[std::size_t(v)]) {
      const auto P = [&](int k) { return mesh.nodes[std::size_t(mesh.faces[f][std::size_t(k)])]; };
      const ElementQuality q = quad_quality({P(0), P(1), P(2), P(3)});
      if (!(q.min_angle_deg >= 15 && q.max_angle_deg <= 165)) return false;
    }
    return true;
  };
  for (const auto& [v, to] : second) {
    bool on_taken = moved[std::size_t(v)] != 0;
    for (std::int32_t w : neighbours[std::size_t(v)]) on_taken = on_taken || (moved[std::size_t(w)] && glm::length(mesh.nodes[std::size_t(w)] - to) < apart);
    if (on_taken) continue;
    const glm::dvec3 was = mesh.nodes[std::size_t(v)];
    mesh.nodes[std::size_t(v)] = to;
    if (!shapely(v)) {
      mesh.nodes[std::size_t(v)] = was;
      continue;
    }
    moved[std::size_t(v)] = 1;
    ++out.feature_nodes, ++out.second_line_nodes;
  }
  // 4. The rim (dual_rim.cpp).
  trim_to_rim(vol, cube_of_node, mesh, out, corner_used, keep_strips);
  return out;
}

}  // namespace tessera::fe
