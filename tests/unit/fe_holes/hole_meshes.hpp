#pragma once
// Procedural meshes the hole tests share.
#include <cmath>

#include "tessera/fe/model/model.hpp"

namespace tessera::fe::test_meshes {

// A ring of quads around an n-gon hole of radius 1 (outer radius 2), in the plane z = 0.
inline FeModel ring(int n) {
  FeModel m;
  const int part = m.push_part({.id = 1, .name = "ring"});
  for (int r = 0; r < 2; ++r)
    for (int i = 0; i < n; ++i) {
      const double a = 2 * M_PI * i / n;
      m.push_node(r * n + i + 1, {(1.0 + r) * std::cos(a), (1.0 + r) * std::sin(a), 0.0});
    }
  for (int i = 0; i < n; ++i) m.push_shell(i + 1, part, {i, (i + 1) % n, n + (i + 1) % n, n + i}, "CQUAD4");
  m.finish_read(nullptr);
  return m;
}

}  // namespace tessera::fe::test_meshes
