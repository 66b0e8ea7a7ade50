#pragma once
// Small FE models built procedurally (PMP style) for the repair tests: a box of quads, an open
// cylinder, a flat grid folded along one node column, a plate. Node ids are index + 1, shell ids too.
#include <cmath>
#include <functional>
#include <map>
#include <numbers>
#include <tuple>
#include <vector>

#include "tessera/fe/model/model.hpp"

namespace tessera::test {

/// Nodes of `m` at integer lattice points, each made once (id = index + 1) where `place` puts it.
class LatticeNodes {
 public:
  LatticeNodes(fe::FeModel& m, std::function<glm::dvec3(int, int, int)> place) : m_(m), place_(std::move(place)) {}
  std::int32_t operator()(int x, int y, int z) {
    auto [it, fresh] = ids_.try_emplace({x, y, z}, std::int32_t(m_.node_count()));
    if (fresh) m_.push_node(std::int64_t(it->second) + 1, place_(x, y, z));
    return it->second;
  }

 private:
  fe::FeModel& m_;
  std::function<glm::dvec3(int, int, int)> place_;
  std::map<std::tuple<int, int, int>, std::int32_t> ids_;
};

/// A plate [0, nx] x [0, ny] of unit quads at z = 0.37 (off any unit grid), one part `part_id`.
// The shells of the part with id `part_id` (indices), in order.
inline std::vector<std::int32_t> shells_of_part(const fe::FeModel& model, std::int64_t part_id) {
  std::vector<std::int32_t> shells;
  for (std::size_t sh = 0; sh < model.shell_count(); ++sh)
    if (model.part(std::size_t(model.shell_part(sh))).id == part_id) shells.push_back(std::int32_t(sh));
  return shells;
}

inline fe::FeModel plate_of_quads(int nx, int ny, std::int64_t part_id = 1) {
  fe::FeModel m;
  const int part = m.push_part({.id = part_id, .name = "plate"});
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) m.push_node(j * (nx + 1) + i + 1, {double(i), double(j), 0.37});
  int id = 1;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int a = j * (nx + 1) + i;
      m.push_shell(id++, part, {a, a + 1, a + nx + 2, a + nx + 1}, "CQUAD4");
    }
  m.finish_read(nullptr);
  return m;
}

/// Unit cube surface, n x n quads per face, outward normals, one part.
inline fe::FeModel box_of_quads(int n) {
  fe::FeModel m;
  m.push_part({.id = 1, .name = "box", .property = "PSHELL"});
  std::map<std::tuple<int, int, int>, std::int32_t> index;
  auto node = [&](int x, int y, int z) {
    auto [it, added] = index.try_emplace({x, y, z}, std::int32_t(m.node_count()));
    if (added) m.push_node(std::int64_t(m.node_count()) + 1, glm::dvec3(x, y, z) / double(n));
    return it->second;
  };
  for (int a = 0; a < 3; ++a)
    for (int side : {0, n})
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          auto at = [&](int u, int v) {
            int p[3];
            p[a] = side; p[(a + 1) % 3] = u; p[(a + 2) % 3] = v;
            return node(p[0], p[1], p[2]);
          };
          std::array<std::int32_t, 4> c{at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)};
          if (side == 0) std::swap(c[1], c[3]);
          m.push_shell(std::int64_t(m.shell_count()) + 1, 0, c, "CQUAD4");
        }
  m.finish_read(nullptr);
  return m;
}

/// Open cylinder of radius 1 along z: `segments` quads around, `rows` along the height 1.
inline fe::FeModel open_cylinder(int segments, int rows) {
  fe::FeModel m;
  m.push_part({.id = 1, .name = "tube", .property = "PSHELL"});
  for (int r = 0; r <= rows; ++r)
    for (int s = 0; s < segments; ++s) {
      const double t = 2 * std::numbers::pi * s / segments;
      m.push_node(std::int64_t(m.node_count()) + 1, {std::cos(t), std::sin(t), double(r) / rows});
    }
  auto at = [&](int r, int s) { return std::int32_t(r * segments + (s % segments)); };
  for (int r = 0; r < rows; ++r)
    for (int s = 0; s < segments; ++s)
      m.push_shell(std::int64_t(m.shell_count()) + 1, 0, {at(r, s), at(r, s + 1), at(r + 1, s + 1), at(r + 1, s)}, "CQUAD4");
  m.finish_read(nullptr);
  return m;
}

/// nx x ny unit quads in the xy plane; nodes with x > fold_x are turned up about the line
/// x = fold_x by fold_deg, so the edges on that line form a crease of fold_deg (0 = flat).
/// `lift(i, j)` adds a z offset to node (i, j) afterwards.
inline fe::FeModel folded_grid(int nx, int ny, int fold_x, double fold_deg,
                               const std::function<double(int, int)>& lift = {}) {
  fe::FeModel m;
  m.push_part({.id = 1, .name = "grid", .property = "PSHELL"});
  const double t = fold_deg * std::numbers::pi / 180;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      glm::dvec3 p(i, j, 0);
      if (i > fold_x) p = {fold_x + (i - fold_x) * std::cos(t), j, (i - fold_x) * std::sin(t)};
      if (lift) p.z += lift(i, j);
      m.push_node(std::int64_t(m.node_count()) + 1, p);
    }
  auto at = [&](int i, int j) { return std::int32_t(j * (nx + 1) + i); };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      m.push_shell(std::int64_t(m.shell_count()) + 1, 0, {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)}, "CQUAD4");
  m.finish_read(nullptr);
  return m;
}

}  // namespace tessera::test
