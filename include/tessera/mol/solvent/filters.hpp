#pragma once
// Filters on solvent molecules (thesis §3.6.1): by radius, charge, distance to the protein's vdW
// surface and speed, combined with and/or and restricted by an optional selection. Pure library:
// positions in, a pass/fail and the filtered value per solvent molecule out (for two-colour or
// gradient colouring). docs/solvent_filters.md.
//
// A solvent molecule is a residue whose atoms are all classified water (or ion, when
// include_ions), the selection language's `water` / `ion`.
//   radius   : max over the molecule's atoms of |x - centre| + vdW radius, Å; centre = mean of the
//              atoms made whole (minimum image relative to the first atom). A lone ion: its radius.
//   charge   : sum of the atoms' partial charges, e (PQR/PSF carry them).
//   distance : min over the molecule's atoms and protein atoms of |x - p| - r_p, Å (distance of an
//              atom centre to the protein's vdW surface), minimum image in the box; passes when
//              <= the filter distance. The value is exact up to the filter distance; beyond it, it
//              is only known to exceed it (some larger value, or +inf).
//   speed    : |minimum-image displacement of the molecule's first atom| / dt, Å/ps, between the
//              previous and the current frame. Without a previous frame (or dt <= 0) the speed is
//              unknown (NaN) and the speed criterion fails.
// Triclinic boxes: positions are wrapped through fractional coordinates and the 27 images by
// -1..1 cell vectors are searched, which contains the minimum image for reduced cells (GROMACS,
// the rhombic dodecahedron) as long as the reach stays below half the cell's smallest width.
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "tessera/core/status.hpp"
#include "tessera/mol/structure/molecule.hpp"
#include "tessera/mol/traj/frame.hpp"

namespace tessera::mol {

class Selection;

/// Closed interval [lo, hi]; lo <= hi, both finite (±inf allowed for an open end).
struct FilterInterval {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool contains(double v) const { return v >= lo && v <= hi; }  // NaN: false
};

enum class FilterCombine : std::uint8_t { all_of, any_of };  // "and", "or"
enum class FilterCriterion : std::uint8_t { none, radius, charge, distance, speed };
const char* to_string(FilterCriterion c);

struct SolventFilterParams {
  std::optional<FilterInterval> radius;    // Å, molecule radius (see above)
  std::optional<FilterInterval> charge;    // e, molecule net charge
  std::optional<double> distance;          // Å, max distance to the protein's vdW surface (>= 0)
  std::optional<FilterInterval> speed;     // Å/ps, first atom's displacement / dt
  FilterCombine combine = FilterCombine::all_of;  // how the active criteria combine
  std::string selection;                   // "" = none; else a molecule must have a selected atom (ANDed)
  bool include_ions = true;                // ions count as solvent molecules
  double time_step_ps = 0.0;               // ps from the previous frame to this one (speed); <= 0 unknown
  FilterCriterion colour_by = FilterCriterion::none;  // which value goes to result.value; none = first active
  int max_threads = 0;                     // 0 = all cores; the result does not depend on it
};

struct SolventFilterResult {
  Status status;                           // invalid_input with a message on bad parameters
  std::vector<std::uint32_t> molecules;    // residue index of each solvent molecule
  std::vector<std::uint8_t> passed;        // per molecule: 1 when it passes the filter
  std::size_t passed_count = 0;
  FilterCriterion value_criterion = FilterCriterion::none;
  std::vector<float> value;                // per molecule: the colour_by criterion's value (empty when none)
  // Per molecule values of each active criterion (empty when inactive); units as in the params.
  std::vector<float> radius, charge, distance, speed;
  double seconds = 0.0;                    // wall time of the evaluation

  /// One byte per atom of mol: 1 for the atoms of passed molecules.
  std::vector<std::uint8_t> atom_mask(const Molecule& mol) const;
};

/// Residue indices of the solvent molecules (water, and ions when include_ions).
std::vector<std::uint32_t> solvent_molecules(const Molecule& mol, bool include_ions = true);

/// Checks the parameters against the molecule; ok or invalid_input saying what is wrong.
Status validate(const SolventFilterParams& params, const Molecule& mol);

/// Evaluates the filter for one frame. positions: mol.atom_count() entries; box: the frame's cell
/// (nullptr or !present: plain distances); previous: the frame before (speed), may be nullptr.
SolventFilterResult filter_solvent(const Molecule& mol, std::span<const glm::vec3> positions, const Box* box,
                                   const Frame* previous, const SolventFilterParams& params);
/// The same with dt taken from the frames' times when params.time_step_ps <= 0.
SolventFilterResult filter_solvent(const Molecule& mol, const Frame& current, const Frame* previous,
                                   const SolventFilterParams& params);

/// Per-frame re-evaluation while playing: keeps the previous frame for the speed criterion and the
/// compiled selection. Frames must come in playing order; a jump (frame index not previous + 1)
/// drops the previous frame, so the speed is unknown for that frame.
class SolventFilter {
 public:
  /// Throws tessera::Error(invalid_input) on bad parameters, ParseError on a bad selection.
  SolventFilter(const Molecule& mol, SolventFilterParams params);
  ~SolventFilter();
  SolventFilter(SolventFilter&&) noexcept;
  SolventFilter& operator=(SolventFilter&&) noexcept;
  const SolventFilterParams& params() const { return params_; }
  const SolventFilterResult& update(const Frame& frame);
  const SolventFilterResult& result() const { return result_; }
  void reset() { has_previous_ = false; }

 private:
  const Molecule* mol_;
  SolventFilterParams params_;
  std::unique_ptr<Selection> selection_;
  Frame previous_;
  bool has_previous_ = false;
  SolventFilterResult result_;
};

}  // namespace tessera::mol
