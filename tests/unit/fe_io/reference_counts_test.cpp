// Every shared FE deck loads and its whole-model topology matches the independent counts in
// /work/shared/data/README.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "tessera/fe/topology/topology.hpp"
#include "tessera/io/fe/fe_io.hpp"
#include "test_paths.hpp"

using namespace tessera;

namespace {
struct Ref {
  const char* file;
  std::size_t shells, parts;
  int components, loops, nonmanifold;
};
const Ref kRefs[] = {
    {"pynastran__wingbox_stitched_together-000.bdf", 2464, 3, 5, 6, 256},
    {"pynastran__ISat_Dploy_Sm.dat", 4612, 8, 16, 58, 586},
    {"pynastran__W1000BOstat.dat", 5740, 14, 12, 28, 99},
    {"pynastran__a101x.dat", 43, 1, 1, 1, 0},
    {"pydyna__beer_can_mesh.k", 3320, 2, 2, 3, 0},
    {"cgal__mech-holes-shark.off", 10192, 1, 1, 4, 0},
};

// Warp angle of a quad: max over both diagonal splits of the angle between the triangle normals.
double warp_deg(const glm::dvec3 p[4]) {
  auto ang = [](glm::dvec3 a, glm::dvec3 b) {
    const double c = glm::dot(glm::normalize(a), glm::normalize(b));
    return glm::degrees(std::acos(std::clamp(c, -1.0, 1.0)));
  };
  const double w1 = ang(glm::cross(p[1] - p[0], p[2] - p[0]), glm::cross(p[2] - p[0], p[3] - p[0]));
  const double w2 = ang(glm::cross(p[2] - p[1], p[3] - p[1]), glm::cross(p[3] - p[1], p[0] - p[1]));
  return std::max(w1, w2);
}
}  // namespace

class ReferenceCounts : public ::testing::TestWithParam<Ref> {};

TEST_P(ReferenceCounts, MatchReadme) {
  const Ref& r = GetParam();
  const fe::FeModel m = io::read_fe_model(test::shared_data(std::string("fe/") + r.file));
  const fe::TopologyResult t = fe::analyze_topology(m);
  EXPECT_EQ(m.shell_count(), r.shells);
  EXPECT_EQ(m.part_count(), r.parts);
  EXPECT_EQ(t.components, r.components);
  EXPECT_EQ(t.boundary_loops, r.loops);
  EXPECT_EQ(t.nonmanifold_edges, r.nonmanifold);
  EXPECT_EQ(int(t.nonmanifold_edge_list.size()), t.nonmanifold_edges);
  EXPECT_EQ(int(t.boundary_edges.size()), t.boundary_edge_count);
  // Every boundary edge belongs to exactly one loop and the walks cover every boundary edge once:
  // each step of a walk (and its closing step, where the walk is closed) is a boundary edge, used by
  // no other step, of the same loop.
  std::map<std::pair<std::int32_t, std::int32_t>, int> edge_index;
  auto key = [](std::int32_t a, std::int32_t b) { return std::make_pair(std::min(a, b), std::max(a, b)); };
  for (std::size_t e = 0; e < t.boundary_edges.size(); ++e) edge_index[key(t.boundary_edges[e][0], t.boundary_edges[e][1])] = int(e);
  ASSERT_EQ(edge_index.size(), t.boundary_edges.size()) << "a boundary edge listed twice";
  ASSERT_EQ(t.boundary_edge_loop.size(), t.boundary_edges.size());
  std::vector<int> walked(t.boundary_edges.size(), 0);
  for (const auto& w : t.boundary_loop_nodes) {
    ASSERT_GE(w.size(), 2u);
    int loop = -1;
    for (std::size_t i = 0; i < w.size(); ++i) {
      const bool closing = i + 1 == w.size();
      if (closing && w.size() == 2) break;  // one edge: the closing step would walk it back
      const auto it = edge_index.find(key(w[i], w[closing ? 0 : i + 1]));
      if (it == edge_index.end()) {
        ASSERT_TRUE(closing) << "walk step " << i << " is not a boundary edge";
        continue;  // an open walk (through a T-joint end)
      }
      ++walked[std::size_t(it->second)];
      if (loop < 0) loop = t.boundary_edge_loop[std::size_t(it->second)];
      EXPECT_EQ(t.boundary_edge_loop[std::size_t(it->second)], loop) << "one walk spans two loops";
    }
  }
  for (std::size_t e = 0; e < walked.size(); ++e) ASSERT_EQ(walked[e], 1) << "boundary edge " << e << " walked " << walked[e] << " times";
  std::set<std::int32_t> loops(t.boundary_edge_loop.begin(), t.boundary_edge_loop.end());
  EXPECT_EQ(int(loops.size()), r.loops);
}

INSTANTIATE_TEST_SUITE_P(SharedData, ReferenceCounts, ::testing::ValuesIn(kRefs),
                         [](const auto& info) {
                           std::string n;
                           for (char c : std::string(info.param.file).substr(0, std::string(info.param.file).find('.')))
                             n.push_back(std::isalnum(static_cast<unsigned char>(c)) ? c : '_');
                           return n;
                         });

TEST(ReferenceCounts, ShellTypes) {
  const auto isat = io::read_fe_model(test::shared_data("fe/pynastran__ISat_Dploy_Sm.dat"));
  int quads = 0, tris = 0;
  for (std::size_t s = 0; s < isat.shell_count(); ++s) (isat.shell_corner_count(s) == 4 ? quads : tris)++;
  EXPECT_EQ(quads, 4580);
  EXPECT_EQ(tris, 32);
  const auto w1000 = io::read_fe_model(test::shared_data("fe/pynastran__W1000BOstat.dat"));
  quads = tris = 0;
  for (std::size_t s = 0; s < w1000.shell_count(); ++s) (w1000.shell_corner_count(s) == 4 ? quads : tris)++;
  EXPECT_EQ(quads, 5641);
  EXPECT_EQ(tris, 99);
  // Part names come from the preprocessors' comments.
  EXPECT_EQ(w1000.part(w1000.find_part(1)).name, "pshell.1");
  const auto wing = io::read_fe_model(test::shared_data("fe/pynastran__wingbox_stitched_together-000.bdf"));
  EXPECT_EQ(wing.part(wing.find_part(2)).name, "skin");
  EXPECT_DOUBLE_EQ(wing.part(wing.find_part(2)).thickness, 0.04);
}

TEST(ReferenceCounts, IsatCoincidentNodesAndResolvedCp) {
  const auto m = io::read_fe_model(test::shared_data("fe/pynastran__ISat_Dploy_Sm.dat"));
  const auto t = fe::analyze_topology(m);
  EXPECT_EQ(t.coincident_nodes, 400);
  EXPECT_EQ(m.coord_systems().size(), 73u);
  std::size_t local = 0;
  for (std::size_t n = 0; n < m.node_count(); ++n) local += m.node_cp(n) != 0;
  EXPECT_EQ(local, m.node_count());  // every GRID is in a local system
  // Flat panels: once CP is resolved no quad warps more than 2.3 degrees.
  double max_warp = 0;
  for (std::size_t s = 0; s < m.shell_count(); ++s) {
    if (m.shell_corner_count(s) != 4) continue;
    glm::dvec3 p[4];
    for (int k = 0; k < 4; ++k) p[k] = m.node_position(m.shell_corners(s)[k]);
    max_warp = std::max(max_warp, warp_deg(p));
  }
  EXPECT_LE(max_warp, 2.31);
  EXPECT_GT(max_warp, 2.0);  // the reference maximum is 2.3, not 0
}

TEST(ReferenceCounts, A101xCylindricalGrids) {
  const auto m = io::read_fe_model(test::shared_data("fe/pynastran__a101x.dat"));
  // GRID 10000 is (r=1, theta=0, z=0) in CORD2C 1 whose axes are global: (1, 0, 0).
  const auto a = m.node_position(m.find_node(10000));
  EXPECT_NEAR(a.x, 1.0, 1e-12);
  EXPECT_NEAR(a.y, 0.0, 1e-12);
  // Every GRID in the CORD2C keeps its radius: compare against the raw X1 of the card text.
  const std::string& text = m.source()->text;
  int checked = 0, cylindrical = 0;
  for (std::size_t pos = text.find("\nGRID"); pos != std::string::npos; pos = text.find("\nGRID", pos + 1)) {
    const std::string line = text.substr(pos + 1, text.find('\n', pos + 1) - pos - 1);
    const long id = std::stol(line.substr(8, 8));
    const double x1 = std::stod(line.substr(24, 8)), x2 = std::stod(line.substr(32, 8));
    const bool cyl = line.substr(16, 8).find('1') != std::string::npos;
    const auto p = m.node_position(m.find_node(id));
    if (cyl) {
      EXPECT_NEAR(std::hypot(p.x, p.y), x1, 1e-9) << id;
      EXPECT_NEAR(std::atan2(p.y, p.x), x2 * M_PI / 180.0, 1e-9) << id;
      ++cylindrical;
    } else {
      EXPECT_NEAR(p.x, x1, 1e-12) << id;
      EXPECT_NEAR(p.y, x2, 1e-12) << id;
    }
    ++checked;
  }
  EXPECT_EQ(checked, 59);
  EXPECT_EQ(cylindrical, 50);
}
