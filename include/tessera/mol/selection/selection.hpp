#pragma once
// VMD-style atom selection language (thesis §3.3.1). Compile once, evaluate for any positions:
//   all none protein nucleic water ion ligand backbone sidechain hydrogen hetatm
//   name resname resid chain segid element index serial  (several values, "to" ranges, * wildcards)
//   x y z beta occupancy charge mass radius with < <= > >= == !=
//   and or not ( )   within D of SEL   same residue as SEL
// (within is periodic when evaluated with a cell; see evaluate())
// A syntax error throws tessera::ParseError whose column points into the selection text.
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "tessera/mol/traj/frame.hpp"
#include "tessera/mol/structure/molecule.hpp"

namespace tessera::mol {

namespace detail { struct SelectionNode; }

class Selection {
 public:
  /// Throws tessera::ParseError (file "selection", line 1, column of the bad token).
  explicit Selection(std::string text);
  ~Selection();
  Selection(Selection&&) noexcept;
  Selection& operator=(Selection&&) noexcept;

  const std::string& text() const { return text_; }
  /// True when the result depends on positions (x/y/z, within); re-evaluate per frame then.
  bool depends_on_positions() const;

  /// Sorted atom indices. positions must have mol.atom_count() entries. With `periodic` (a cell
  /// that is present), `within` measures minimum-image distances, as MDAnalysis' default does;
  /// without it distances are plain, as VMD's are (what a display of unwrapped atoms wants).
  /// Images up to one cell away are considered, so D should stay below half the cell's width.
  std::vector<std::uint32_t> evaluate(const Molecule& mol, std::span<const glm::vec3> positions, const Box* periodic = nullptr) const;
  std::vector<std::uint32_t> evaluate(const Molecule& mol) const { return evaluate(mol, mol.positions); }
  /// One byte per atom, 1 when selected.
  std::vector<std::uint8_t> mask(const Molecule& mol, std::span<const glm::vec3> positions, const Box* periodic = nullptr) const;

 private:
  std::string text_;
  std::unique_ptr<detail::SelectionNode> root_;
};

/// One-off helper: compile and evaluate on the molecule's own positions.
std::vector<std::uint32_t> select(const Molecule& mol, const std::string& text);

}  // namespace tessera::mol
