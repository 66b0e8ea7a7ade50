#pragma once
// Runs tests/unit/fe_quality/vtk_oracle.py (VTK 9 vtkMeshQuality under /usr/bin/python3) on element
// corners and compares our metrics with its values, element by element.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "tessera/fe/quality/quality_metrics.hpp"
#include "test_paths.hpp"

namespace tessera::test {

struct VtkQuad {
  double edge_ratio, min_angle, max_angle, warpage, skew, taper, scaled_jacobian;
  double diagonal_ratio;  // numpy, not VTK
};
struct VtkTria {
  double edge_ratio, min_angle, max_angle, scaled_jacobian;
  double median_ratio;  // numpy, not VTK
};

inline void run_vtk_oracle(const std::vector<std::array<glm::dvec3, 4>>& quads,
                           const std::vector<std::array<glm::dvec3, 3>>& trias, const std::string& tag,
                           std::vector<VtkQuad>& out_q, std::vector<VtkTria>& out_t) {
  const auto dir = out_dir("fe_quality");
  const auto in = dir / (tag + "_in.bin"), out = dir / (tag + "_out.bin");
  {
    std::ofstream f(in, std::ios::binary);
    const std::int64_t n[2] = {std::int64_t(quads.size()), std::int64_t(trias.size())};
    f.write(reinterpret_cast<const char*>(n), sizeof n);
    for (const auto& q : quads) f.write(reinterpret_cast<const char*>(q.data()), sizeof q);
    for (const auto& t : trias) f.write(reinterpret_cast<const char*>(t.data()), sizeof t);
  }
  const std::string cmd = "/usr/bin/python3 " + source_dir("tests/unit/fe_quality/vtk_oracle.py").string() + " " +
                          in.string() + " " + out.string();
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd << " failed (is python3-vtk9 installed? scripts/install-deps.sh)";
  std::ifstream f(out, std::ios::binary);
  out_q.resize(quads.size());
  out_t.resize(trias.size());
  f.read(reinterpret_cast<char*>(out_q.data()), std::streamsize(out_q.size() * sizeof(VtkQuad)));
  f.read(reinterpret_cast<char*>(out_t.data()), std::streamsize(out_t.size() * sizeof(VtkTria)));
  ASSERT_TRUE(f) << "short oracle output " << out;
}

struct OracleTolerance {
  double angle_deg = 1e-6;  // min/max angle
  double warp_deg = 1e-5;   // acos(cbrt(q)) loses digits near 0 deg: sqrt(2 eps) rad = 1e-6 deg
  double ratio = 1e-9;      // relative, edge ratio
  double value = 1e-9;      // absolute, skew, taper, scaled Jacobian
};

/// Counts mismatches (and reports the first few) between our metrics and VTK's.
inline int compare_with_vtk(const std::vector<std::array<glm::dvec3, 4>>& quads,
                            const std::vector<std::array<glm::dvec3, 3>>& trias, const std::string& tag,
                            const OracleTolerance& tol = {}) {
  std::vector<VtkQuad> vq;
  std::vector<VtkTria> vt;
  run_vtk_oracle(quads, trias, tag, vq, vt);
  if (vq.size() != quads.size() || vt.size() != trias.size()) return -1;
  int bad = 0;
  auto check = [&](bool ok, const char* what, std::size_t i, double ours, double theirs) {
    if (ok) return;
    if (++bad <= 10) ADD_FAILURE() << tag << " element " << i << " " << what << ": ours " << ours << " vtk " << theirs;
  };
  auto near_rel = [](double a, double b, double rel) { return std::abs(a - b) <= rel * std::max(1.0, std::abs(b)); };
  for (std::size_t i = 0; i < quads.size(); ++i) {
    const fe::ElementQuality q = fe::quad_quality(quads[i]);
    const VtkQuad& v = vq[i];
    check(near_rel(q.edge_ratio, v.edge_ratio, tol.ratio), "edge_ratio", i, q.edge_ratio, v.edge_ratio);
    check(std::abs(q.min_angle_deg - v.min_angle) <= tol.angle_deg, "min_angle", i, q.min_angle_deg, v.min_angle);
    check(std::abs(q.max_angle_deg - v.max_angle) <= tol.angle_deg, "max_angle", i, q.max_angle_deg, v.max_angle);
    const double vtk_warp = std::acos(std::clamp(std::cbrt(v.warpage), -1.0, 1.0)) * 180.0 / M_PI;
    check(std::abs(q.warping_deg - vtk_warp) <= tol.warp_deg, "warping = acos(cbrt(q))", i, q.warping_deg, vtk_warp);
    check(std::abs(q.skew - v.skew) <= tol.value, "skew", i, q.skew, v.skew);
    check(near_rel(q.taper, v.taper, tol.value), "taper", i, q.taper, v.taper);
    check(std::abs(q.scaled_jacobian - v.scaled_jacobian) <= tol.value, "scaled_jacobian", i, q.scaled_jacobian,
          v.scaled_jacobian);
    check(std::abs(q.aspect * v.edge_ratio - 1.0) <= tol.ratio, "aspect = 1/edge_ratio", i, q.aspect, v.edge_ratio);
    check(std::abs(q.distortion - v.diagonal_ratio) <= tol.value, "distortion", i, q.distortion, v.diagonal_ratio);
  }
  for (std::size_t i = 0; i < trias.size(); ++i) {
    const fe::ElementQuality q = fe::tria_quality(trias[i]);
    const VtkTria& v = vt[i];
    check(near_rel(q.edge_ratio, v.edge_ratio, tol.ratio), "tria edge_ratio", i, q.edge_ratio, v.edge_ratio);
    check(std::abs(q.min_angle_deg - v.min_angle) <= tol.angle_deg, "tria min_angle", i, q.min_angle_deg, v.min_angle);
    check(std::abs(q.max_angle_deg - v.max_angle) <= tol.angle_deg, "tria max_angle", i, q.max_angle_deg, v.max_angle);
    check(std::abs(q.scaled_jacobian - v.scaled_jacobian) <= tol.value, "tria scaled_jacobian", i, q.scaled_jacobian,
          v.scaled_jacobian);
    check(std::abs(q.distortion - v.median_ratio) <= tol.value, "tria distortion", i, q.distortion, v.median_ratio);
    check(std::abs(q.aspect * v.edge_ratio - 1.0) <= tol.ratio, "tria aspect", i, q.aspect, v.edge_ratio);
  }
  return bad;
}

}  // namespace tessera::test
