// build_ses_mesh: the mesh is a closed, consistently oriented 2-manifold (every directed edge once,
// its reverse once), outward (positive enclosed volume), and its area and volume approach build_ses's
// exact ones as the resolution grows: one atom (4πr²), two atoms with a free torus (build_ses, itself
// checked against the surface of revolution in ses_test), crambin.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include <unistd.h>

#include "tessera/io/atomic_file.hpp"
#include "tessera/io/mol/ses_mesh_io.hpp"
#include "tessera/io/mol/xyzr.hpp"
#include "tessera/mol/surface/ses.hpp"
#include "tessera/mol/surface/ses_mesh.hpp"
#include "test_paths.hpp"

using namespace tessera;

namespace {

// Every directed edge exactly once and its reverse exactly once: closed and consistently oriented.
void expect_closed_oriented(const mol::SesMeshResult& m) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  int bad = 0;
  for (const auto& [e, n] : directed) {
    auto r = directed.find({e.second, e.first});
    bad += n != 1 || r == directed.end() || r->second != 1;
  }
  EXPECT_EQ(bad, 0) << "edges not shared by exactly two oppositely oriented triangles";
  for (const auto& t : m.triangles)
    for (auto v : t) ASSERT_LT(v, m.vertices.size());
}

struct Exact {
  double area, volume;
};

Exact exact(const mol::ReducedSurface& rs) {
  const mol::SesResult s = mol::build_ses(rs);
  EXPECT_TRUE(s.status.ok());
  return {s.area, s.volume};
}

}  // namespace

TEST(SesMesh, OneAtomIsASphere) {
  const std::vector<glm::dvec4> atoms{{0.1, -0.2, 0.3, 1.7}};
  const auto rs = mol::build_reduced_surface(atoms);
  const double area = 4 * M_PI * 1.7 * 1.7, volume = 4 * M_PI / 3 * std::pow(1.7, 3);
  for (double res : {2.0, 4.0}) {
    const auto m = mol::build_ses_mesh(rs, {.resolution = res});
    ASSERT_TRUE(m.status.ok()) << m.status.message;
    expect_closed_oriented(m);
    EXPECT_NEAR(m.area / area, 1, res == 2 ? 0.03 : 0.01);
    EXPECT_NEAR(m.volume / volume, 1, res == 2 ? 0.02 : 0.006);
  }
}

TEST(SesMesh, TwoAtomsWithAFreeTorus) {
  for (double L : {3.0, 4.2}) {  // 4.2: R < r_p, a spindle
    const std::vector<glm::dvec4> atoms{{0, 0, 0, 1.8}, {0.3, 0.4, L, 1.5}};
    const auto rs = mol::build_reduced_surface(atoms);
    const Exact ref = exact(rs);
    double err2 = 0;
    for (double res : {2.0, 4.0}) {
      const auto m = mol::build_ses_mesh(rs, {.resolution = res});
      ASSERT_TRUE(m.status.ok()) << m.status.message;
      expect_closed_oriented(m);
      const double err = std::abs(m.area / ref.area - 1);
      EXPECT_LT(err, res == 2 ? 0.03 : 0.012) << "L " << L << " resolution " << res;
      EXPECT_NEAR(m.volume / ref.volume, 1, 0.02) << "L " << L << " resolution " << res;
      if (res == 2) err2 = err;
      else EXPECT_LT(err, err2 + 1e-3);
    }
  }
}

TEST(SesMesh, CrambinClosedAndConverging) {
  const auto atoms = io::read_xyzr(test::shared_data("mol/pdb/1crn.xyzr"));
  const auto rs = mol::build_reduced_surface(atoms);
  ASSERT_TRUE(rs.status.ok());
  const Exact ref = exact(rs);
  double err2 = 0;
  for (double res : {2.0, 4.0}) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto m = mol::build_ses_mesh(rs, {.resolution = res});
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    ASSERT_TRUE(m.status.ok()) << m.status.message;
    std::printf("1crn at %.0f/Å: %zu triangles, area %.1f (exact %.1f, %+.2f%%), volume %.1f (exact %.1f, %+.2f%%), %.0f ms\n", res,
                m.triangles.size(), m.area, ref.area, 100 * (m.area / ref.area - 1), m.volume, ref.volume,
                100 * (m.volume / ref.volume - 1), ms);
    expect_closed_oriented(m);
    const double err = std::abs(m.area / ref.area - 1);
    EXPECT_LT(err, res == 2 ? 0.015 : 0.005);  // measured 0.30% and 0.08%
    EXPECT_NEAR(m.volume / ref.volume, 1, 0.005);  // measured 0.08% and 0.02%
    if (res == 2) err2 = err;
    else EXPECT_LT(err, err2);
  }
}

TEST(SesMesh, RefusesHugeGridsAndBadInput) {
  const std::vector<glm::dvec4> atoms{{0, 0, 0, 1.5}, {400, 400, 400, 1.5}};
  const auto rs = mol::build_reduced_surface(atoms);
  auto m = mol::build_ses_mesh(rs, {.resolution = 2});
  EXPECT_EQ(m.status.code, StatusCode::invalid_input);
  EXPECT_NE(m.status.message.find("200M"), std::string::npos) << m.status.message;
  m = mol::build_ses_mesh(rs, {.resolution = 0});
  EXPECT_EQ(m.status.code, StatusCode::invalid_input);
  EXPECT_TRUE(mol::build_ses_mesh(mol::ReducedSurface{}).triangles.empty());
}

TEST(SesMesh, WritesObjAndBinaryPly) {
  const std::vector<glm::dvec4> atoms{{0, 0, 0, 1.6}};
  const auto m = mol::build_ses_mesh(mol::build_reduced_surface(atoms), {.resolution = 2});
  ASSERT_TRUE(m.status.ok());
  const auto dir = std::filesystem::temp_directory_path() / ("tessera-ses-mesh-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  io::write_triangle_mesh(dir / "s.obj", m.vertices, m.triangles);
  io::write_triangle_mesh(dir / "s.PLY", m.vertices, m.triangles);
  const std::string obj = io::read_file(dir / "s.obj"), ply = io::read_file(dir / "s.PLY");
  std::size_t v = 0, f = 0;
  for (std::size_t at = 0; at < obj.size(); at = obj.find('\n', at) + 1) v += obj.compare(at, 2, "v ") == 0, f += obj.compare(at, 2, "f ") == 0;
  EXPECT_EQ(v, m.vertices.size());
  EXPECT_EQ(f, m.triangles.size());
  const std::string head = "element vertex " + std::to_string(m.vertices.size()) + "\n";
  EXPECT_NE(ply.find(head), std::string::npos);
  const std::size_t body = ply.find("end_header\n") + 11;
  EXPECT_EQ(ply.size() - body, m.vertices.size() * 12 + m.triangles.size() * 13);
  EXPECT_THROW(io::write_triangle_mesh(dir / "s.stl", m.vertices, m.triangles), Error);
  std::filesystem::remove_all(dir);
}
