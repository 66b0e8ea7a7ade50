// build_reduced_surface and update_reduced_surface against the brute-force oracle
// (tests/support/rs_oracle.hpp) on real proteins, on degenerate input (four or more atoms on one
// probe sphere, collinear triples, coincident and buried atoms, atoms far apart, cavities), and the
// piecewise update against full builds on the adk trajectory.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include "rs_oracle.hpp"
#include "tessera/io/mol/structure.hpp"
#include "tessera/io/mol/xyzr.hpp"
#include "tessera/io/traj/open_trajectory.hpp"
#include "tessera/mol/surface/reduced_surface.hpp"
#include "test_paths.hpp"

using namespace tessera;
using mol::rs_none;

namespace {

// A face as a value: its atoms counter-clockwise from the lowest, the probe rounded to 1e-6 Å.
using FaceId = std::tuple<std::array<std::uint32_t, 3>, std::array<long long, 3>>;

FaceId face_id(const mol::RsFace& f) {
  auto a = f.atoms;
  while (a[0] > a[1] || a[0] > a[2]) std::rotate(a.begin(), a.begin() + 1, a.end());
  return {a, {std::llround(f.probe.x * 1e6), std::llround(f.probe.y * 1e6), std::llround(f.probe.z * 1e6)}};
}

std::multiset<FaceId> faces_of(const mol::ReducedSurface& rs) {
  std::multiset<FaceId> s;
  for (auto& f : rs.faces) s.insert(face_id(f));
  return s;
}

using EdgeId = std::tuple<std::array<std::uint32_t, 2>, FaceId, FaceId>;
std::multiset<EdgeId> edges_of(const mol::ReducedSurface& rs) {
  std::multiset<EdgeId> s;
  for (auto& e : rs.edges)
    s.insert({e.atoms, e.faces[0] == rs_none ? FaceId{} : face_id(rs.faces[e.faces[0]]),
              e.faces[1] == rs_none ? FaceId{} : face_id(rs.faces[e.faces[1]])});
  return s;
}

// Components as values: their faces, vertices, counts and outer flag.
using ComponentId = std::tuple<std::set<FaceId>, std::vector<std::uint32_t>, bool, int, int, int>;
std::multiset<ComponentId> components_of(const mol::ReducedSurface& rs) {
  std::vector<std::set<FaceId>> faces(rs.components.size());
  for (auto& f : rs.faces) faces[f.component].insert(face_id(f));
  std::multiset<ComponentId> s;
  for (std::size_t c = 0; c < rs.components.size(); ++c) {
    const auto& k = rs.components[c];
    s.insert({faces[c], rs.component_vertices[c], k.outer, k.vertices, k.edges, k.faces});
  }
  return s;
}

void expect_same_surface(const mol::ReducedSurface& a, const mol::ReducedSurface& b) {
  EXPECT_EQ(a.faces.size(), b.faces.size());
  EXPECT_EQ(a.edges.size(), b.edges.size());
  EXPECT_TRUE(faces_of(a) == faces_of(b)) << "face sets differ";
  EXPECT_TRUE(edges_of(a) == edges_of(b)) << "edge sets differ";
  {
    const auto ea = edges_of(a), eb = edges_of(b);
    std::vector<EdgeId> only_a, only_b;
    std::set_difference(ea.begin(), ea.end(), eb.begin(), eb.end(), std::back_inserter(only_a));
    std::set_difference(eb.begin(), eb.end(), ea.begin(), ea.end(), std::back_inserter(only_b));
    for (auto& e : only_a) ADD_FAILURE() << "edge only in the first: " << std::get<0>(e)[0] << "-" << std::get<0>(e)[1] << (std::get<0>(std::get<1>(e))[0] == 0 && std::get<0>(std::get<1>(e))[1] == 0 ? " free" : "");
    for (auto& e : only_b) ADD_FAILURE() << "edge only in the second: " << std::get<0>(e)[0] << "-" << std::get<0>(e)[1] << (std::get<0>(std::get<1>(e))[0] == 0 && std::get<0>(std::get<1>(e))[1] == 0 ? " free" : "");
  }
  EXPECT_TRUE(components_of(a) == components_of(b)) << "components differ";
  EXPECT_EQ(a.buried_atoms, b.buried_atoms);
}

// What every reduced surface must satisfy: each face side has an edge naming the face, edges
// are ordered and turn between their faces, components count what they hold.
void expect_sound(const mol::ReducedSurface& rs) {
  ASSERT_TRUE(rs.status.ok()) << rs.status.message;
  for (std::uint32_t f = 0; f < rs.faces.size(); ++f) {
    const auto& face = rs.faces[f];
    const glm::dvec3 a(rs.atoms[face.atoms[0]]), b(rs.atoms[face.atoms[1]]), c(rs.atoms[face.atoms[2]]);
    EXPECT_GT(glm::dot(glm::cross(b - a, c - a), face.probe - a), 0) << "face " << f << " wound away from its probe";
    for (int k = 0; k < 3; ++k) {
      ASSERT_NE(face.edges[k], rs_none);
      const auto& e = rs.edges[face.edges[k]];
      EXPECT_TRUE(e.faces[0] == f || e.faces[1] == f);
      EXPECT_EQ(e.component, face.component);
      for (auto atom : face.atoms) EXPECT_NEAR(glm::distance(face.probe, glm::dvec3(rs.atoms[atom])), rs.atoms[atom].w + rs.probe_radius, 1e-6);
    }
  }
  // Free edges count in their component's edges but close nothing: 3F = 2E over the edges with faces.
  std::vector<int> e(rs.components.size()), sided(rs.components.size()), fc(rs.components.size());
  for (auto& edge : rs.edges) {
    EXPECT_LT(edge.atoms[0], edge.atoms[1]);
    EXPECT_EQ(edge.faces[0] == rs_none, edge.faces[1] == rs_none);
    ++e[edge.component];
    sided[edge.component] += edge.faces[0] != rs_none;
  }
  for (auto& f : rs.faces) ++fc[f.component];
  for (std::size_t c = 0; c < rs.components.size(); ++c) {
    EXPECT_EQ(rs.components[c].edges, e[c]);
    EXPECT_EQ(rs.components[c].faces, fc[c]);
    EXPECT_EQ(rs.components[c].vertices, int(rs.component_vertices[c].size()));
    if (fc[c]) { EXPECT_EQ(3 * fc[c], 2 * sided[c]) << "component " << c << " does not close"; }
  }
}

std::vector<glm::dvec4> crambin() { return io::read_xyzr(test::shared_data("mol/pdb/1crn.xyzr")); }

}  // namespace

TEST(ReducedSurface, Crambin_MatchesOracleAndNanoShaper) {
  const auto atoms = crambin();
  const auto t0 = std::chrono::steady_clock::now();
  const auto rs = mol::build_reduced_surface(atoms, {.probe_radius = 1.4});
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::printf("1crn: %zu faces, %zu edges, %zu components in %.2f ms\n", rs.faces.size(), rs.edges.size(), rs.components.size(), ms);
  expect_sound(rs);
  const auto oracle = test::oracle_reduced_surface(atoms, 1.4);
  expect_same_surface(rs, oracle);
  std::set<std::uint32_t> vertices;
  for (auto& cv : rs.component_vertices) vertices.insert(cv.begin(), cv.end());
  EXPECT_EQ(vertices.size(), 221u);
  EXPECT_EQ(rs.faces.size(), 460u);
  std::set<std::pair<std::uint32_t, std::uint32_t>> pairs;
  for (auto& e : rs.edges) pairs.insert({e.atoms[0], e.atoms[1]});
  EXPECT_EQ(pairs.size(), 671u);
  ASSERT_EQ(rs.components.size(), 2u);
  // The outer surface has five handles (V 217, E 675, F 450); one cavity (V 7, E 15, F 10).
  EXPECT_TRUE(rs.components[0].outer);
  EXPECT_EQ(rs.components[0].euler(), -8);
  EXPECT_FALSE(rs.components[1].outer);
  EXPECT_EQ(rs.components[1].euler(), 2);
  EXPECT_EQ(rs.buried_atoms, 327 - 221);
}

namespace {

std::vector<glm::dvec4> adk_frame(std::size_t frame, std::size_t* frames = nullptr) {
  static const auto m = [] {
    io::StructureReadParams p;
    p.detect_bonds = false;
    p.compute_secondary = false;
    return io::read_structure(test::shared_data("mol/traj/adk.psf"), p);
  }();
  static auto reader = io::open_trajectory(test::shared_data("mol/traj/adk_dims.dcd"), m.atom_count(), {.use_index_cache = false});
  if (frames) *frames = reader->frame_count();
  mol::Frame f;
  reader->read_frame(frame, f);
  std::vector<glm::dvec4> a;
  for (std::size_t i = 0; i < m.atom_count(); ++i) a.emplace_back(glm::dvec3(f.positions[i]), m.radius[i]);
  return a;
}

// Faces sharing a probe must not overlap seen from it: their triangles of contact directions,
// projected round the mean direction, add up to the hull of all of them.
void expect_no_overlap_at_shared_probes(const mol::ReducedSurface& rs) {
  std::map<std::array<long long, 3>, std::vector<std::uint32_t>> by_probe;
  for (std::uint32_t f = 0; f < rs.faces.size(); ++f) by_probe[std::get<1>(face_id(rs.faces[f]))].push_back(f);
  for (auto& [probe_id, fs] : by_probe) {
    if (fs.size() < 2) continue;
    const glm::dvec3 p = rs.faces[fs[0]].probe;
    std::set<std::uint32_t> atoms;
    for (auto f : fs) atoms.insert(rs.faces[f].atoms.begin(), rs.faces[f].atoms.end());
    glm::dvec3 mean(0.0);
    for (auto a : atoms) mean += glm::normalize(glm::dvec3(rs.atoms[a]) - p);
    const glm::dvec3 w = glm::normalize(mean), u = glm::normalize(glm::cross(w, glm::dvec3(0.3, 0.5, 0.8))), v = glm::cross(w, u);
    auto at = [&](std::uint32_t a) {
      const glm::dvec3 d = glm::normalize(glm::dvec3(rs.atoms[a]) - p);
      return glm::dvec2(glm::dot(d, u), glm::dot(d, v)) / glm::dot(d, w);  // gnomonic: straight edges stay straight
    };
    auto cross2 = [](glm::dvec2 a, glm::dvec2 b) { return a.x * b.y - a.y * b.x; };
    double sum = 0;
    for (auto f : fs) {
      const auto& t = rs.faces[f].atoms;
      sum += std::abs(cross2(at(t[1]) - at(t[0]), at(t[2]) - at(t[0]))) / 2;
    }
    std::vector<glm::dvec2> pts;
    for (auto a : atoms) pts.push_back(at(a));
    std::sort(pts.begin(), pts.end(), [](auto a, auto b) { return a.x != b.x ? a.x < b.x : a.y < b.y; });
    std::vector<glm::dvec2> hull;
    for (int pass = 0; pass < 2; ++pass) {
      const std::size_t base = hull.size();
      for (auto q : pts) {
        while (hull.size() >= base + 2 && cross2(hull[hull.size() - 1] - hull[hull.size() - 2], q - hull[hull.size() - 2]) <= 0) hull.pop_back();
        hull.push_back(q);
      }
      hull.pop_back();
      std::reverse(pts.begin(), pts.end());
    }
    double area = 0;
    for (std::size_t k = 0; k < hull.size(); ++k) area += cross2(hull[k], hull[(k + 1) % hull.size()]) / 2;
    EXPECT_NEAR(sum, std::abs(area), 1e-9 * (1 + sum)) << fs.size() << " faces at one probe overlap";
    EXPECT_EQ(fs.size(), atoms.size() - 2) << "a fan of " << atoms.size() << " atoms";
  }
}

std::vector<glm::dvec4> shell(int count, double radius, double atom_radius) {
  std::vector<glm::dvec4> a;
  const double golden = M_PI * (3 - std::sqrt(5.0));
  for (int i = 0; i < count; ++i) {
    const double z = 1 - (2 * i + 1) / double(count), r = std::sqrt(1 - z * z);
    a.emplace_back(radius * r * std::cos(golden * i), radius * r * std::sin(golden * i), radius * z, atom_radius);
  }
  return a;
}

}  // namespace

TEST(ReducedSurface, Cube_FourAtomsPerProbeAreFannedWithoutOverlap) {
  std::vector<glm::dvec4> a;
  for (int c = 0; c < 8; ++c) a.emplace_back(3.0 * (c & 1), 3.0 * (c >> 1 & 1), 3.0 * (c >> 2 & 1), 1.5);
  const auto rs = mol::build_reduced_surface(a, {.probe_radius = 1.4});
  expect_sound(rs);
  ASSERT_EQ(rs.components.size(), 1u);
  // Six probes over the cube's sides, each touching four atoms: 12 faces, 12 + 6 diagonal edges.
  EXPECT_EQ(rs.faces.size(), 12u);
  EXPECT_EQ(rs.edges.size(), 18u);
  EXPECT_EQ(rs.components[0].euler(), 2);
  EXPECT_TRUE(rs.components[0].outer);
  expect_no_overlap_at_shared_probes(rs);
  // The same surface however the atoms are numbered or shifted far from the origin.
  std::vector<glm::dvec4> b(a.rbegin(), a.rend());
  for (auto& x : b) x += glm::dvec4(1000.25, -2000.5, 3000.75, 0);
  const auto moved = mol::build_reduced_surface(b, {.probe_radius = 1.4});
  expect_sound(moved);
  EXPECT_EQ(moved.faces.size(), 12u);
  expect_no_overlap_at_shared_probes(moved);
}

TEST(ReducedSurface, HexagonRings_SixAtomsOnOneProbeSphere) {
  // Two stacked rings of six: the probes on the axis touch six atoms each.
  std::vector<glm::dvec4> a;
  for (int z = 0; z < 2; ++z)
    for (int k = 0; k < 6; ++k) a.emplace_back(2.4 * std::cos(k * M_PI / 3), 2.4 * std::sin(k * M_PI / 3), 2.6 * z, 1.6);
  const auto rs = mol::build_reduced_surface(a, {.probe_radius = 1.4});
  expect_sound(rs);
  for (auto& c : rs.components)
    if (c.faces) { EXPECT_EQ(c.euler() % 2, 0); }
  expect_no_overlap_at_shared_probes(rs);
  int six = 0;
  std::map<std::array<long long, 3>, int> at;
  for (auto& f : rs.faces) six += ++at[std::get<1>(face_id(f))] == 4;
  EXPECT_EQ(six, 2) << "both axis probes fanned into four faces";
}

TEST(ReducedSurface, CollinearAtoms_FreeEdgesAndAClosedCap) {
  // A straight chain: the probe rolls round each bonded pair (free edges), never round the ends.
  std::vector<glm::dvec4> chain{{0, 0, 0, 1.5}, {2, 0, 0, 1.5}, {4, 0, 0, 1.5}};
  auto rs = mol::build_reduced_surface(chain, {.probe_radius = 1.4});
  expect_sound(rs);
  ASSERT_EQ(rs.edges.size(), 2u);
  EXPECT_EQ(rs.edges[0].faces[0], rs_none);
  EXPECT_EQ(rs.components.size(), 1u) << "the two free tori share the middle atom: one surface";
  EXPECT_EQ(rs.faces.size(), 0u);
  // With a fourth atom beside the middle one, the collinear triple makes no face and the rest closes.
  chain.push_back({2, 2.5, 0, 1.5});
  rs = mol::build_reduced_surface(chain, {.probe_radius = 1.4});
  expect_sound(rs);
  expect_same_surface(rs, test::oracle_reduced_surface(chain, 1.4));
  for (auto& c : rs.components) EXPECT_EQ(c.euler(), c.faces ? 2 : 1);
}

TEST(ReducedSurface, CoincidentAndBuriedAtoms_LeaveTheSurfaceAsItWas) {
  const auto atoms = crambin();
  const auto base = mol::build_reduced_surface(atoms);
  auto more = atoms;
  more.push_back(atoms[40]);                                       // the same sphere twice
  more.push_back(glm::dvec4(glm::dvec3(atoms[100]), 0.7));         // a small atom inside another
  more.push_back(glm::dvec4(glm::dvec3(atoms[7]) + 0.05, atoms[7].w));  // nearly coincident (stays an atom)
  more.push_back({0, 0, 0, -1});                                   // ignored
  const auto rs = mol::build_reduced_surface(more);
  expect_sound(rs);
  EXPECT_EQ(rs.ignored_atoms, 1);
  std::multiset<FaceId> base_faces = faces_of(base), faces;
  for (auto& f : rs.faces)
    if (std::max({f.atoms[0], f.atoms[1], f.atoms[2]}) < atoms.size() || true) faces.insert(face_id(f));
  // The exact duplicate and the enclosed atom change nothing; the shifted one may.
  auto dup = atoms;
  dup.push_back(atoms[40]);
  dup.push_back(glm::dvec4(glm::dvec3(atoms[100]), 0.7));
  const auto same = mol::build_reduced_surface(dup);
  expect_sound(same);
  EXPECT_TRUE(faces_of(same) == base_faces);
  EXPECT_TRUE(edges_of(same) == edges_of(base));
  EXPECT_EQ(same.buried_atoms, base.buried_atoms + 2);
  for (auto& c : rs.components)
    if (c.faces) { EXPECT_EQ(c.euler() % 2, 0); }
}

TEST(ReducedSurface, FarApartAtoms_IsolatedAtomsAndFreePairs) {
  const std::vector<glm::dvec4> a{{0, 0, 0, 1.5}, {100, 0, 0, 1.5}, {102, 0, 0, 1.5}, {0, 0, 50, 1.2}};
  const auto rs = mol::build_reduced_surface(a);
  expect_sound(rs);
  ASSERT_EQ(rs.components.size(), 3u);  // one free pair, two isolated atoms
  EXPECT_EQ(rs.edges.size(), 1u);
  EXPECT_EQ(rs.edges[0].atoms, (std::array<std::uint32_t, 2>{1, 2}));
  int isolated = 0;
  for (std::size_t c = 0; c < rs.components.size(); ++c) isolated += rs.components[c].vertices == 1;
  EXPECT_EQ(isolated, 2);
  EXPECT_EQ(rs.buried_atoms, 0);
  expect_same_surface(rs, test::oracle_reduced_surface(a, 1.4));
}

TEST(ReducedSurface, TwoMolecules_BothOuterSurfacesAndBothCavities) {
  auto atoms = crambin();
  const std::size_t n = atoms.size();
  for (std::size_t i = 0; i < n; ++i) atoms.push_back(atoms[i] + glm::dvec4(60, 5, -3, 0));
  const auto rs = mol::build_reduced_surface(atoms);
  expect_sound(rs);
  EXPECT_EQ(rs.faces.size(), 920u);
  ASSERT_EQ(rs.components.size(), 4u);
  int outer = 0;
  for (auto& c : rs.components) outer += c.outer;
  EXPECT_EQ(outer, 2);
  const auto no_cavities = mol::build_reduced_surface(atoms, {.cavities = false});
  expect_sound(no_cavities);
  EXPECT_EQ(no_cavities.components.size(), 2u);
  EXPECT_EQ(no_cavities.faces.size(), 900u);
}

TEST(ReducedSurface, Shell_EnclosesACavity) {
  const auto a = shell(160, 9.0, 1.8);
  const auto rs = mol::build_reduced_surface(a);
  expect_sound(rs);
  ASSERT_EQ(rs.components.size(), 2u);
  EXPECT_NE(rs.components[0].outer, rs.components[1].outer);
  for (auto& c : rs.components) EXPECT_EQ(c.euler(), 2);
  expect_same_surface(rs, test::oracle_reduced_surface(a, 1.4));
}

TEST(ReducedSurface, ThreadCount_DoesNotChangeTheResult) {
  for (const auto& atoms : {crambin(), adk_frame(0)}) {
    const auto one = mol::build_reduced_surface(atoms, {.max_threads = 1});
    const auto two = mol::build_reduced_surface(atoms, {.max_threads = 2});
    const auto three = mol::build_reduced_surface(atoms, {.max_threads = 3});
    expect_sound(one);
    EXPECT_TRUE(one.faces == two.faces && one.faces == three.faces);
    EXPECT_TRUE(one.edges == two.edges && one.edges == three.edges);
    EXPECT_TRUE(one.components == two.components && one.component_vertices == two.component_vertices);
  }
}

TEST(ReducedSurface, AdkFrame0_MatchesOracle) {
  const auto atoms = adk_frame(0);
  const auto rs = mol::build_reduced_surface(atoms);
  expect_sound(rs);
  expect_same_surface(rs, test::oracle_reduced_surface(atoms, 1.4));
  for (auto& c : rs.components)
    if (c.faces) { EXPECT_LE(c.euler(), 2); }  // a cavity pinched at one atom has V 21 E 60 F 40: odd, as in the oracle
}

TEST(ReducedSurface, Tem1ProteinFrames_MatchOracle) {
  io::StructureReadParams p;
  p.detect_bonds = false;
  p.compute_secondary = false;
  const auto m = io::read_structure(test::shared_data("mol/traj/tem1/tem1_water.pqr"), p);
  auto reader = io::open_trajectory(test::shared_data("mol/traj/tem1/tem1_water_40ps.xtc"), m.atom_count(), {.use_index_cache = false});
  mol::Frame f;
  for (std::size_t frame : {std::size_t(0), reader->frame_count() - 1}) {
    reader->read_frame(frame, f);
    std::vector<glm::dvec4> atoms;
    for (std::size_t i = 0; i < m.atom_count(); ++i)
      if (m.classification[i] == mol::AtomClass::protein) atoms.emplace_back(glm::dvec3(f.positions[i]), m.radius[i]);
    const auto rs = mol::build_reduced_surface(atoms);
    expect_sound(rs);
    expect_same_surface(rs, test::oracle_reduced_surface(atoms, 1.4));
  }
}

TEST(ReducedSurfaceUpdate, FewMovedAtoms_SameAsFullBuild) {
  auto atoms = crambin();
  auto rs = mol::build_reduced_surface(atoms);
  for (std::uint32_t i : {3u, 50u, 51u, 200u, 326u}) atoms[i] += glm::dvec4(0.3, -0.2, 0.25, 0);
  const auto r = mol::update_reduced_surface(rs, atoms);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_FALSE(r.rebuilt);
  EXPECT_EQ(r.moved_atoms, 5);
  expect_sound(rs);
  const auto full = mol::build_reduced_surface(atoms);
  EXPECT_TRUE(rs.faces == full.faces);
  EXPECT_TRUE(rs.edges == full.edges);
  EXPECT_TRUE(rs.components == full.components);
  EXPECT_GT(r.faces_added + r.faces_removed, 0);
}

TEST(ReducedSurfaceUpdate, AdkTrajectory_PiecewiseEqualsFullBuildOnEveryFrame) {
  std::size_t frames = 0;
  auto rs = mol::build_reduced_surface(adk_frame(0, &frames));
  ASSERT_EQ(frames, 98u);
  for (std::size_t i = 1; i < frames; ++i) {
    const auto atoms = adk_frame(i);
    // rebuild_fraction 1: never the shortcut, always the piecewise path.
    const bool sound = rs.status.ok();
    const auto r = mol::update_reduced_surface(rs, atoms, {}, {.motion_threshold = 0, .rebuild_fraction = 1.0});
    EXPECT_EQ(r.rebuilt, !sound) << "frame " << i << ": only an unsound surface is rebuilt";
    const auto full = mol::build_reduced_surface(atoms);
    // The same answer as the full build, also where that reports a defect (see EveryFrameCloses).
    EXPECT_EQ(r.status.ok(), full.status.ok()) << "frame " << i << ": " << r.status.message;
    ASSERT_TRUE(rs.faces == full.faces) << "frame " << i;
    ASSERT_TRUE(rs.edges == full.edges) << "frame " << i;
    ASSERT_TRUE(rs.components == full.components) << "frame " << i;
  }
}

TEST(ReducedSurfaceUpdate, Threshold_OnlyAtomsOverItMove) {
  auto rs = mol::build_reduced_surface(adk_frame(0));
  const auto frame0 = rs.atoms;
  const auto atoms = adk_frame(5);
  const double threshold = 0.5;
  int over = 0;
  for (std::size_t i = 0; i < atoms.size(); ++i) over += glm::distance(glm::dvec3(atoms[i]), glm::dvec3(frame0[i])) > threshold;
  const auto r = mol::update_reduced_surface(rs, atoms, {}, {.motion_threshold = threshold, .rebuild_fraction = 1.0});
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(r.moved_atoms, over);
  EXPECT_GT(over, 0);
  EXPECT_LT(over, int(atoms.size()));
  for (std::size_t i = 0; i < atoms.size(); ++i) {
    const bool moved = glm::distance(glm::dvec3(atoms[i]), glm::dvec3(frame0[i])) > threshold;
    EXPECT_EQ(rs.atoms[i], moved ? atoms[i] : frame0[i]) << "atom " << i;
  }
  // The surface is the full build of the filtered positions.
  const auto full = mol::build_reduced_surface(rs.atoms);
  EXPECT_TRUE(rs.faces == full.faces);
  EXPECT_TRUE(rs.edges == full.edges);
  // Past rebuild_fraction the update is a full build, with the same answer.
  auto rs2 = mol::build_reduced_surface(adk_frame(0));
  const auto r2 = mol::update_reduced_surface(rs2, atoms, {}, {.motion_threshold = threshold, .rebuild_fraction = 0.0});
  EXPECT_TRUE(r2.rebuilt);
  EXPECT_TRUE(rs2.faces == rs.faces);
}

// Frame 28 holds four atoms on one probe sphere to within 1e-7..2e-6 Å (how far depends on which
// triple's probe one measures from), one of them inside the triangle of the other three seen from
// the probe: every pair must take the same decision there.
TEST(ReducedSurface, AdkTrajectory_EveryFrameCloses) {
  std::size_t frames = 0;
  adk_frame(0, &frames);
  std::vector<std::size_t> bad;
  for (std::size_t i = 0; i < frames; ++i) {
    const auto rs = mol::build_reduced_surface(adk_frame(i));
    if (!rs.status.ok()) bad.push_back(i), std::printf("frame %zu: %s\n", i, rs.status.message.c_str());
  }
  EXPECT_TRUE(bad.empty()) << bad.size() << " of " << frames << " frames do not close";
  const auto rs = mol::build_reduced_surface(adk_frame(28));
  expect_sound(rs);
}

TEST(ReducedSurface, Tem1ProteinEveryTenthFrame_Closes) {
  io::StructureReadParams p;
  p.detect_bonds = false;
  p.compute_secondary = false;
  const auto m = io::read_structure(test::shared_data("mol/traj/tem1/tem1_water.pqr"), p);
  auto reader = io::open_trajectory(test::shared_data("mol/traj/tem1/tem1_water_40ps.xtc"), m.atom_count(), {.use_index_cache = false});
  ASSERT_EQ(reader->frame_count(), 200u);
  mol::Frame f;
  for (std::size_t frame = 0; frame < reader->frame_count(); frame += 10) {
    reader->read_frame(frame, f);
    std::vector<glm::dvec4> atoms;
    for (std::size_t i = 0; i < m.atom_count(); ++i)
      if (m.classification[i] == mol::AtomClass::protein) atoms.emplace_back(glm::dvec3(f.positions[i]), m.radius[i]);
    const auto rs = mol::build_reduced_surface(atoms);
    EXPECT_TRUE(rs.status.ok()) << "frame " << frame << ": " << rs.status.message;
  }
}

TEST(ReducedSurface, FourthAtomInsideTheTriangle_ClosesAtEveryDistance) {
  // Three atoms round the z axis, their upper probe on it; a fourth below the probe, inside the
  // triangle seen from it, `gap` Å outside (> 0) or inside (< 0) the probe sphere. Near the
  // sphere (the tent's probes may lie far closer to the opposite atom than `gap`) it is taken as
  // just outside (one face) or resolved exactly; far off, exactly (three faces when inside).
  for (double gap : {0.0, 1e-9, -1e-9, 1e-7, -1e-7, 2e-6, -2e-6, 1e-3, -1e-3}) {
    std::vector<glm::dvec4> a;
    for (int k = 0; k < 3; ++k) a.emplace_back(2.5 * std::cos(2 * M_PI * k / 3 + 0.1), 2.5 * std::sin(2 * M_PI * k / 3 + 0.1), 0.0, 1.6);
    const double h = std::sqrt(3.0 * 3.0 - 2.5 * 2.5);
    a.emplace_back(0.01, -0.02, h - (1.0 + 1.4) - gap, 1.0);
    const auto rs = mol::build_reduced_surface(a);
    expect_sound(rs);
    int upper = 0;
    for (auto& f : rs.faces) upper += f.probe.z > 0.5 * h;
    if (std::abs(gap) < 1e-4) {
      EXPECT_TRUE(upper == 1 || upper == 3) << "gap " << gap << ": " << upper << " faces";
    } else {
      EXPECT_EQ(upper, gap > 0 ? 1 : 3) << "gap " << gap;
      expect_same_surface(rs, test::oracle_reduced_surface(a, 1.4));
    }
  }
}

TEST(ReducedSurface, FarOffAtom_IsRefusedNotSwallowed) {
  // One atom 1e300 Å away once made the relative tolerances swallow crambin: a two-atom "surface".
  auto atoms = crambin();
  atoms[10] = {1e300, 0, 0, 1.5};
  const auto rs = mol::build_reduced_surface(atoms);
  EXPECT_EQ(rs.status.code, StatusCode::invalid_input);
  EXPECT_NE(rs.status.message.find("from the origin"), std::string::npos) << rs.status.message;
  atoms[10] = {mol::rs_max_coordinate / 2, 0, 0, 1.5};  // far but accepted: crambin keeps its surface
  const auto ok = mol::build_reduced_surface(atoms);
  ASSERT_TRUE(ok.status.ok()) << ok.status.message;
  EXPECT_GT(ok.faces.size(), 400u);
}
