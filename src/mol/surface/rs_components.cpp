// From the grown state to the ReducedSurface consumers read: a canonical order (faces by sorted
// atoms then probe, edges by atoms then faces), so two builds compare with == whatever the thread
// count or the order of discovery; the face-edge links with a closure check; the components
// (faces joined across edges, free edges with their atoms' faces, isolated atoms alone), their Euler counts, and
// outer vs cavity by the sign of the RS polyhedron's volume (faces wound towards the probe).
#include <algorithm>
#include <numeric>
#include <string>
#include <tuple>

#include "rs_internal.hpp"

namespace tessera::mol::rs {
namespace {

std::string name(const FaceKey& k) {
  return "(" + std::to_string(k.atoms[0]) + " " + std::to_string(k.atoms[1]) + " " + std::to_string(k.atoms[2]) + ")";
}

}  // namespace

ReducedSurface finalize(const AtomTable& table, std::span<const glm::dvec4> atoms, double rp, const SurfaceState& state,
                        bool keep_cavities) {
  ReducedSurface rs;
  rs.probe_radius = rp;
  rs.atoms.assign(atoms.begin(), atoms.end());
  const std::uint32_t n = std::uint32_t(atoms.size());
  for (auto s : table.state) rs.ignored_atoms += s == AtomState::ignored;

  std::vector<FaceRec> faces;
  faces.reserve(state.faces.size());
  for (const auto& [key, probe] : state.faces) faces.push_back({key, probe});
  std::sort(faces.begin(), faces.end(), [](const FaceRec& a, const FaceRec& b) {
    return std::tie(a.key.atoms, a.probe.x, a.probe.y, a.probe.z, a.key.side) <
           std::tie(b.key.atoms, b.probe.x, b.probe.y, b.probe.z, b.key.side);
  });
  FaceMap<std::uint32_t> index;
  index.reserve(faces.size());
  rs.faces.resize(faces.size());
  for (std::uint32_t f = 0; f < faces.size(); ++f) {
    index.emplace(faces[f].key, f);
    rs.faces[f].atoms = oriented_atoms(faces[f].key);
    rs.faces[f].probe = faces[f].probe;
  }

  int problems = 0;
  std::string first_problem;
  auto problem = [&](std::string what) {
    if (!problems++) first_problem = std::move(what);
  };
  rs.edges.reserve(state.edges.size());
  for (const EdgeRec& e : state.edges) {
    RsEdge out{{e.i, e.j}, {rs_none, rs_none}, rs_none};
    if (!e.free) {
      const std::uint32_t *a = index.find(e.f0), *b = index.find(e.f1);
      if (!a || !b) {
        problem("edge " + std::to_string(e.i) + "-" + std::to_string(e.j) + " names a missing face " + name(!a ? e.f0 : e.f1));
        continue;
      }
      out.faces = {*a, *b};
    }
    rs.edges.push_back(out);
  }
  std::sort(rs.edges.begin(), rs.edges.end(), [](const RsEdge& a, const RsEdge& b) { return std::tie(a.atoms, a.faces) < std::tie(b.atoms, b.faces); });
  // faces[0] holds the edge running atoms[0] → atoms[1], faces[1] the reverse.
  for (std::uint32_t e = 0; e < rs.edges.size(); ++e) {
    const RsEdge& edge = rs.edges[e];
    if (edge.faces[0] == rs_none) continue;
    for (int s = 0; s < 2; ++s) {
      RsFace& f = rs.faces[edge.faces[s]];
      const std::uint32_t from = edge.atoms[s], to = edge.atoms[1 - s];
      int k = 0;
      while (k < 3 && !(f.atoms[k] == from && f.atoms[(k + 1) % 3] == to)) ++k;
      if (k == 3) {
        problem("edge " + std::to_string(from) + "-" + std::to_string(to) + " is not a side of face " + std::to_string(edge.faces[s]));
      } else if (f.edges[k] != rs_none) {
        problem("face " + std::to_string(edge.faces[s]) + " side " + std::to_string(k) + " has two edges");
      } else {
        f.edges[k] = e;
      }
    }
  }
  for (std::uint32_t f = 0; f < rs.faces.size(); ++f)
    for (int k = 0; k < 3; ++k)
      if (rs.faces[f].edges[k] == rs_none)
        problem("face " + std::to_string(f) + " " + name(faces[f].key) + " side " + std::to_string(k) + " has no edge (the surface does not close)");

  // Components: faces joined across edges.
  std::vector<std::uint32_t> parent(rs.faces.size());
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const RsEdge& e : rs.edges)
    if (e.faces[0] != rs_none) {
      const std::uint32_t a = find(e.faces[0]), b = find(e.faces[1]);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  std::vector<std::uint32_t> comp_of_root(rs.faces.size(), rs_none);
  auto new_component = [&] {
    rs.components.emplace_back();
    rs.component_vertices.emplace_back();
    return std::uint32_t(rs.components.size() - 1);
  };
  for (std::uint32_t f = 0; f < rs.faces.size(); ++f) {
    const std::uint32_t r = find(f);
    if (comp_of_root[r] == rs_none) comp_of_root[r] = new_component();
    rs.faces[f].component = comp_of_root[r];
  }
  // A free edge belongs to the surface its atoms are vertices of (a side chain's tip the probe
  // rolls all the way round is part of the protein's surface: measured apart, its atoms' convex
  // patches would count twice); free edges of atoms without faces join where they share an atom.
  std::vector<std::uint32_t> face_component(n, rs_none);  // the lowest, as the oracle decides
  for (const RsFace& f : rs.faces)
    for (auto a : f.atoms) face_component[a] = std::min(face_component[a], f.component);
  std::vector<std::uint32_t> chain(n);
  std::iota(chain.begin(), chain.end(), 0u);
  auto chain_root = [&](std::uint32_t x) {
    while (chain[x] != x) x = chain[x] = chain[chain[x]];
    return x;
  };
  for (const RsEdge& e : rs.edges)
    if (e.faces[0] == rs_none && face_component[e.atoms[0]] == rs_none && face_component[e.atoms[1]] == rs_none) {
      const std::uint32_t a = chain_root(e.atoms[0]), b = chain_root(e.atoms[1]);
      if (a != b) chain[std::max(a, b)] = std::min(a, b);
    }
  std::vector<std::uint32_t> chain_component(n, rs_none);
  for (RsEdge& e : rs.edges) {
    if (e.faces[0] != rs_none) {
      e.component = rs.faces[e.faces[0]].component;
    } else if (face_component[e.atoms[0]] != rs_none || face_component[e.atoms[1]] != rs_none) {
      e.component = face_component[e.atoms[0]] != rs_none ? face_component[e.atoms[0]] : face_component[e.atoms[1]];
    } else {
      std::uint32_t& c = chain_component[chain_root(e.atoms[0])];
      if (c == rs_none) c = new_component();
      e.component = c;
    }
  }
  std::vector<std::uint32_t> isolated = state.isolated;
  std::sort(isolated.begin(), isolated.end());
  isolated.erase(std::unique(isolated.begin(), isolated.end()), isolated.end());
  {
    // (component, atom) pairs; an atom's repeats in the component it was last seen in are
    // skipped at once (most atoms are in one component), the rest go by sort and unique.
    std::vector<std::uint64_t> member;
    member.reserve(n);
    std::vector<std::uint32_t> last(n, rs_none);
    auto add = [&](std::uint32_t c, std::uint32_t a) {
      if (last[a] == c) return;
      last[a] = c;
      member.push_back(std::uint64_t(c) << 32 | a);
    };
    for (const RsFace& f : rs.faces)
      for (auto a : f.atoms) add(f.component, a);
    for (const RsEdge& e : rs.edges)
      for (auto a : e.atoms) add(e.component, a);
    for (auto a : isolated) add(new_component(), a);
    std::sort(member.begin(), member.end());
    member.erase(std::unique(member.begin(), member.end()), member.end());
    for (std::uint64_t m : member) rs.component_vertices[m >> 32].push_back(std::uint32_t(m));
  }
  std::vector<std::uint8_t> vertex(n, 0);
  for (std::size_t c = 0; c < rs.components.size(); ++c) {
    auto& cv = rs.component_vertices[c];
    for (auto a : cv) vertex[a] = 1;
    rs.components[c].vertices = int(cv.size());
  }
  for (const RsFace& f : rs.faces) ++rs.components[f.component].faces;
  for (const RsEdge& e : rs.edges) ++rs.components[e.component].edges;
  // Signed volume about the component's first vertex (keeps the products small).
  std::vector<double> volume(rs.components.size(), 0.0);
  for (const RsFace& f : rs.faces) {
    const glm::dvec3 o(atoms[rs.component_vertices[f.component][0]]);
    const glm::dvec3 a = glm::dvec3(atoms[f.atoms[0]]) - o, b = glm::dvec3(atoms[f.atoms[1]]) - o, c = glm::dvec3(atoms[f.atoms[2]]) - o;
    volume[f.component] += glm::dot(a, glm::cross(b, c)) / 6;
  }
  for (std::size_t c = 0; c < rs.components.size(); ++c) rs.components[c].outer = volume[c] >= 0;
  for (std::uint32_t i = 0; i < n; ++i) rs.buried_atoms += table.state[i] != AtomState::ignored && !vertex[i];
  if (problems)
    rs.status = Status::error(StatusCode::internal, "reduced surface: " + std::to_string(problems) + " defects, first: " + first_problem);

  if (!keep_cavities && std::any_of(rs.components.begin(), rs.components.end(), [](const RsComponent& c) { return !c.outer; })) {
    SurfaceState kept;
    for (const auto& [key, probe] : state.faces) {
      if (rs.components[rs.faces[*index.find(key)].component].outer) kept.faces.emplace(key, probe);
    }
    for (const EdgeRec& e : state.edges)
      if (e.free || kept.faces.count(e.f0)) kept.edges.push_back(e);
    kept.isolated = state.isolated;
    return finalize(table, atoms, rp, kept, true);
  }
  return rs;
}

}  // namespace tessera::mol::rs
