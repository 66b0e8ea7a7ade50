#pragma once
// One trajectory frame: positions of every atom at one time, plus the periodic cell.
// Frames are handed between threads as std::shared_ptr<const Frame>, never copied per consumer.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

namespace tessera::mol {

/// Periodic cell as lengths and angles (the MDAnalysis/PDB CRYST1 convention).
struct Box {
  bool present = false;                             // false: the file has no cell for this frame
  std::array<float, 3> lengths{0.0f, 0.0f, 0.0f};   // Å (a, b, c)
  std::array<float, 3> angles_deg{90.0f, 90.0f, 90.0f};  // degrees (alpha, beta, gamma)

  /// Cell vectors as matrix columns (a along x, b in the xy plane), Å.
  glm::mat3 matrix() const;
  /// Lengths and angles from three cell vectors (rows of a GROMACS box), Å.
  static Box from_vectors(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c);
};

struct Frame {
  std::size_t index = 0;               // 0-based frame number in the trajectory
  std::vector<glm::vec3> positions;    // Å, one per atom, in file order
  Box box;
  double time_ps = 0.0;                // simulation time, ps
  std::int64_t step = 0;               // integration step when the format stores it, else index
};

/// Linear interpolation between two frames of the same atom count; t in [0,1] (0 gives a).
/// The box is interpolated too; positions are not unwrapped, so interpolate made-whole frames.
void interpolate(const Frame& a, const Frame& b, float t, Frame& out);

/// Periodic make-whole for display: within each group (residue or molecule) every atom is moved
/// by whole cell vectors to its minimum image relative to the group's first atom, so molecules
/// split across the box are drawn in one piece. group_offsets: groups.size()+1 atom offsets
/// (group g is atoms [offsets[g], offsets[g+1])). Does nothing without a box.
void make_whole(Frame& frame, std::span<const std::uint32_t> group_offsets);

struct Molecule;
/// Group offsets for make_whole: one group per residue (waters, ions, ligands are residues).
std::vector<std::uint32_t> residue_groups(const Molecule& mol);

}  // namespace tessera::mol
