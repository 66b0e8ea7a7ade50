// DSSP (Kabsch & Sander 1983, Biopolymers 22:2577): electrostatic backbone H-bond energy
//   E = 0.084 * 332 * (1/r_ON + 1/r_CH - 1/r_OH - 1/r_CN) kcal/mol, bond when E < -0.5,
// n-turns from H-bonds CO(i)->NH(i+n), helices from two consecutive n-turns, bridges and ladders
// from H-bond patterns between residues, ladders joined across small bulges.
#include <algorithm>
#include <array>
#include <cmath>

#include <string>

#include "tessera/core/spatial_grid.hpp"
#include "tessera/core/status.hpp"
#include "tessera/mol/structure/secondary_structure.hpp"

namespace tessera::mol {
namespace {

struct Backbone {
  std::uint32_t residue;  // index into Molecule::residues
  glm::vec3 n, ca, c, o, h;
  bool has_h = false;     // false for the first residue of a segment and prolines
  bool is_pro = false;
  int segment = 0;        // residues in one segment are chained by peptide bonds
};

struct HBond { int partner = -1; float energy = 0.0f; };

float hbond_energy(const Backbone& donor, const Backbone& acceptor) {
  if (!donor.has_h) return 0.0f;
  constexpr float k = 0.084f * 332.0f;
  const float r_on = glm::distance(acceptor.o, donor.n), r_ch = glm::distance(acceptor.c, donor.h);
  const float r_oh = glm::distance(acceptor.o, donor.h), r_cn = glm::distance(acceptor.c, donor.n);
  if (r_on < 0.5f || r_ch < 0.5f || r_oh < 0.5f || r_cn < 0.5f) return -9.9f;  // DSSP's floor
  return std::max(-9.9f, k * (1.0f / r_on + 1.0f / r_ch - 1.0f / r_oh - 1.0f / r_cn));
}

void keep_best(std::array<HBond, 2>& best, int partner, float e) {
  if (e < best[0].energy) { best[1] = best[0]; best[0] = {partner, e}; }
  else if (e < best[1].energy) best[1] = {partner, e};
}

}  // namespace

DsspResult compute_dssp(const Molecule& mol, const DsspParams& params, Progress& progress) {
  return compute_dssp(mol, mol.positions, params, progress);
}

DsspResult compute_dssp(const Molecule& mol, std::span<const glm::vec3> positions, const DsspParams& params, Progress& progress) {
  if (positions.empty()) positions = mol.positions;
  DsspResult result;
  if (positions.size() != mol.atom_count()) {
    result.status = Status::error(StatusCode::invalid_input, "DSSP: " + std::to_string(positions.size()) + " positions for " +
                                                                 std::to_string(mol.atom_count()) + " atoms");
    return result;
  }
  const std::size_t nres = mol.residues.size();
  result.per_residue.assign(nres, SecondaryStructure::coil);
  result.dssp_code.assign(nres, ' ');

  // 1. Backbone of protein residues that have N, CA, C and O.
  std::vector<Backbone> bb;
  for (std::uint32_t r = 0; r < nres; ++r) {
    const Residue& res = mol.residues[r];
    if (res.atom_count == 0 || mol.classification[res.first_atom] != AtomClass::protein) continue;
    int found = 0;
    Backbone b;
    b.residue = r;
    for (std::uint32_t a = res.first_atom; a < res.first_atom + res.atom_count; ++a) {
      const std::string& nm = mol.name[a];
      const glm::vec3& p = positions[a];
      if (nm == "N" && !(found & 1)) { b.n = p; found |= 1; }
      else if (nm == "CA" && !(found & 2)) { b.ca = p; found |= 2; }
      else if (nm == "C" && !(found & 4)) { b.c = p; found |= 4; }
      else if ((nm == "O" || nm == "OT1" || nm == "O1") && !(found & 8)) { b.o = p; found |= 8; }
    }
    if (found != 15) continue;
    b.is_pro = res.name == "PRO";
    bb.push_back(b);
  }
  const int n = int(bb.size());
  if (n == 0) return result;
  int seg = 0;
  for (int i = 0; i < n; ++i) {
    if (i > 0) {
      const bool same_chain = mol.residues[bb[i].residue].chain == mol.residues[bb[i - 1].residue].chain;
      const bool peptide = glm::distance(bb[i - 1].c, bb[i].n) < 2.5f;
      if (!same_chain || !peptide) ++seg;
      else if (!bb[i].is_pro) {
        // Amide H on the N, opposite the previous carbonyl O, 1.0 Å (DSSP's construction).
        const glm::vec3 co = bb[i - 1].c - bb[i - 1].o;
        const float l = glm::length(co);
        if (l > 1e-3f) { bb[i].h = bb[i].n + co / l; bb[i].has_h = true; }
      }
    }
    bb[i].segment = seg;
  }
  progress.check();

  // 2. H-bond energies for residue pairs with Cα closer than ca_cutoff; two best per side.
  std::vector<std::array<HBond, 2>> acceptor_of(n);  // for donor NH(i): best CO partners
  std::vector<glm::vec3> ca(n);
  for (int i = 0; i < n; ++i) ca[i] = bb[i].ca;
  SpatialGrid grid(ca, params.ca_cutoff);
  for (int i = 0; i < n; ++i) {
    if ((i & 1023) == 0) { progress.check(); progress.report(i, 2 * n); }
    grid.for_each_within(ca[i], params.ca_cutoff, [&](std::uint32_t ju, float) {
      const int j = int(ju);
      if (j == i) return;
      // NH(i) -> CO(j); DSSP skips CO(i-1) -> NH(i), the peptide's own pair.
      if (j == i - 1 && bb[j].segment == bb[i].segment) return;
      const float e = hbond_energy(bb[i], bb[j]);
      if (e < params.hbond_energy_cutoff) keep_best(acceptor_of[i], j, e);
    });
  }
  // hbond(a, b): CO of a bonded to NH of b.
  auto hbond = [&](int a, int b) {
    if (a < 0 || b < 0 || a >= n || b >= n) return false;
    for (const HBond& h : acceptor_of[b])
      if (h.partner == a && h.energy < params.hbond_energy_cutoff) return true;
    return false;
  };
  for (int i = 0; i < n; ++i)
    for (const HBond& h : acceptor_of[i])
      if (h.partner >= 0) ++result.hbonds;
  auto no_break = [&](int a, int b) { return a >= 0 && b < n && bb[a].segment == bb[b].segment; };

  // 3. n-turns and helices.
  std::vector<char> code(n, ' ');
  std::array<std::vector<char>, 6> turn;  // turn[k][i]: k-turn starts at i
  for (int k = 3; k <= 5; ++k) {
    turn[k].assign(n, 0);
    for (int i = 0; i + k < n; ++i)
      if (no_break(i, i + k) && hbond(i, i + k)) turn[k][i] = 1;
  }
  // Alpha helices win over everything; 3-10 and pi helices are placed only where all k residues
  // are still free (or already that helix), as in DSSP, so they never nibble at H or E ends.
  auto helix = [&](int k, char letter) {
    for (int i = 1; i + k < n; ++i) {
      if (!turn[k][i - 1] || !turn[k][i]) continue;
      bool free = true;
      for (int r = i; r < i + k && letter != 'H'; ++r) free = free && (code[r] == ' ' || code[r] == letter);
      if (free)
        for (int r = i; r < i + k; ++r) code[r] = letter;
    }
  };
  helix(4, 'H');

  // 4. Bridges (parallel 'p', antiparallel 'a') and ladders.
  struct Bridge { int i, j; char type; };
  std::vector<Bridge> bridges;
  for (int i = 1; i + 1 < n; ++i) {
    if (!no_break(i - 1, i + 1)) continue;
    grid.for_each_within(ca[i], params.ca_cutoff, [&](std::uint32_t ju, float) {
      const int j = int(ju);
      if (j <= i + 2 || j + 1 >= n || !no_break(j - 1, j + 1)) return;
      if ((hbond(i - 1, j) && hbond(j, i + 1)) || (hbond(j - 1, i) && hbond(i, j + 1)))
        bridges.push_back({i, j, 'p'});
      else if ((hbond(i, j) && hbond(j, i)) || (hbond(i - 1, j + 1) && hbond(j - 1, i + 1)))
        bridges.push_back({i, j, 'a'});
    });
  }
  std::sort(bridges.begin(), bridges.end(), [](const Bridge& a, const Bridge& b) { return a.i != b.i ? a.i < b.i : a.j < b.j; });
  struct Ladder { int i0, i1, j0, j1; char type; };  // i0..i1 paired with j range
  std::vector<Ladder> ladders;
  for (const Bridge& br : bridges) {
    bool extended = false;
    for (Ladder& l : ladders) {
      if (l.type != br.type || br.i != l.i1 + 1 || !no_break(l.i1, br.i)) continue;
      if (br.type == 'p' && br.j == l.j1 + 1 && no_break(l.j1, br.j)) { l.i1 = br.i; l.j1 = br.j; extended = true; break; }
      if (br.type == 'a' && br.j == l.j0 - 1 && no_break(br.j, l.j0)) { l.i1 = br.i; l.j0 = br.j; extended = true; break; }
    }
    if (!extended) ladders.push_back({br.i, br.i, br.j, br.j, br.type});
  }
  // Bulge-linked ladders: same type, gaps <= 1 on one strand and <= 4 on the other (DSSP).
  std::vector<char> linked(ladders.size(), 0);
  for (std::size_t a = 0; a < ladders.size(); ++a)
    for (std::size_t b = a + 1; b < ladders.size(); ++b) {
      const Ladder &l1 = ladders[a], &l2 = ladders[b];
      if (l1.type != l2.type || !no_break(l1.i0, l2.i1)) continue;
      const int gi = l2.i0 - l1.i1;
      const int gj = l1.type == 'p' ? l2.j0 - l1.j1 : l1.j0 - l2.j1;
      if (gi < 1 || gj < 1) continue;
      if ((gi <= 2 && gj <= 5) || (gi <= 5 && gj <= 2)) {
        linked[a] = linked[b] = 1;
        for (int r = l1.i1; r <= l2.i0; ++r) code[r] = code[r] == 'H' ? 'H' : 'E';
        const int j_lo = l1.type == 'p' ? l1.j1 : l2.j1, j_hi = l1.type == 'p' ? l2.j0 : l1.j0;
        for (int r = j_lo; r <= j_hi; ++r) code[r] = code[r] == 'H' ? 'H' : 'E';
      }
    }
  for (std::size_t a = 0; a < ladders.size(); ++a) {
    const Ladder& l = ladders[a];
    const char letter = (l.i1 > l.i0 || linked[a]) ? 'E' : 'B';
    for (int r = l.i0; r <= l.i1; ++r) if (code[r] != 'H' && code[r] != 'E') code[r] = letter;
    for (int r = l.j0; r <= l.j1; ++r) if (code[r] != 'H' && code[r] != 'E') code[r] = letter;
  }

  // 5. Minor helices, then turns where nothing else was assigned.
  helix(3, 'G');
  helix(5, 'I');
  for (int k = 3; k <= 5; ++k)
    for (int i = 0; i + k < n; ++i)
      if (turn[k][i])
        for (int r = i + 1; r < i + k; ++r)
          if (code[r] == ' ') code[r] = 'T';

  for (int i = 0; i < n; ++i) {
    const char c = code[i];
    result.dssp_code[bb[i].residue] = c;
    SecondaryStructure s = SecondaryStructure::coil;
    if (c == 'H') s = SecondaryStructure::helix;
    else if (c == 'G' || c == 'I') s = params.minor_helix_as_helix ? SecondaryStructure::helix : SecondaryStructure::turn;
    else if (c == 'E' || c == 'B') s = SecondaryStructure::strand;
    else if (c == 'T') s = SecondaryStructure::turn;
    result.per_residue[bb[i].residue] = s;
  }
  progress.report(1.0);
  return result;
}

DsspResult assign_secondary_structure(Molecule& mol, const DsspParams& params, Progress& progress) {
  DsspResult r = compute_dssp(mol, params, progress);
  for (std::size_t i = 0; i < mol.residues.size(); ++i) mol.residues[i].ss = r.per_residue[i];
  mol.ss_source = SecondarySource::dssp;
  return r;
}

}  // namespace tessera::mol
