#pragma once
// Regions of interest for solvent pathlines (thesis §3.6.2): the region within which solvent
// molecules are tracked. Geometric regions (sphere, box, cylinder, points) are tested on a solvent
// molecule's FIRST atom (the oxygen of a water), with the periodic minimum image of that atom
// relative to the region's centre (as MDAnalysis' distance_array(..., box=) measures), so a region
// near the cell wall sees the molecules on the other side. A selection region is re-evaluated per
// frame on that frame's positions and cell (periodic `within`); a molecule is inside when the
// selection picks any of its atoms.
#include <memory>
#include <optional>
#include <functional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "tessera/mol/selection/selection.hpp"
#include "tessera/mol/solvent/periodic_cell.hpp"
#include "tessera/mol/traj/frame.hpp"

namespace tessera::mol {

enum class RoiKind { sphere, box, cylinder, points, selection };
const char* to_string(RoiKind k);

class Roi {
 public:
  static Roi sphere(glm::dvec3 centre, double radius);                    // Å
  static Roi box(glm::dvec3 lo, glm::dvec3 hi);                           // Å, corners (any order)
  static Roi cylinder(glm::dvec3 a, glm::dvec3 b, double radius);         // Å, axis end caps a, b
  static Roi points(std::vector<glm::dvec3> points, double radius);       // Å: within radius of any
  static Roi selection(std::string text);  // throws ParseError on bad syntax

  RoiKind kind() const { return kind_; }
  bool geometric() const { return kind_ != RoiKind::selection; }
  /// Geometric regions: is p, or one of its periodic images in `cell`, inside?
  bool contains(const glm::dvec3& p, const PeriodicCell& cell) const;
  bool contains(const glm::dvec3& p, const Box& cell) const { return contains(p, PeriodicCell(cell)); }
  /// The compiled selection (selection regions only, else nullptr).
  const Selection* compiled() const { return selection_.get(); }
  /// Axis-aligned bounds of a geometric region (Å); false for a selection.
  bool bounds(glm::dvec3& lo, glm::dvec3& hi) const;
  std::string describe() const;  // "sphere (1, 2, 3) r 6 Å", "selection \"within 3 of resid 1\""

 private:
  RoiKind kind_ = RoiKind::sphere;
  glm::dvec3 a_{0.0}, b_{0.0};           // sphere centre / box lo / cylinder a; box hi / cylinder b
  double radius_ = 0.0;                  // Å
  std::vector<glm::dvec3> points_;
  std::shared_ptr<const Selection> selection_;
  double reach_ = 0.0;                   // Å: distance from the centre to the farthest point inside
  bool inside_plain(const glm::dvec3& p) const;  // no periodicity
  bool inside_images(const glm::dvec3& centre, const glm::dvec3& d, const PeriodicCell& cell) const;
};

/// Minimum-image form of the displacement d in `cell` (unchanged without a cell): whole cell
/// vectors removed, then the shortest of the 27 neighbouring images for a triclinic cell.
inline glm::dvec3 minimum_image(const glm::dvec3& d, const Box& cell) { return PeriodicCell(cell).minimum_image(d); }

/// Parses the CLI region spec: "sphere x y z r", "box x0 y0 z0 x1 y1 z1",
/// "cylinder x0 y0 z0 x1 y1 z1 r", "points FILE r" (FILE: one "x y z" per line, '#' comments);
/// anything else is a selection. Bad specs throw Error(invalid_input) saying what was expected.
/// `read_file` reads a points file (the caller's io: mol reads no files itself); without one a
/// points spec is refused.
Roi parse_roi(const std::string& spec, const std::function<std::string(const std::string& path)>& read_file = {});
/// The points of a points file's text; `where` names it in errors.
std::vector<glm::dvec3> parse_points_text(const std::string& text, const std::string& where);

}  // namespace tessera::mol
