#pragma once
// Solvent pathlines by streaming ROI tracking (thesis §3.6.2, [BGB+08]): which solvent molecules
// enter a region of interest, when (visits), and the path they take while inside (optionally
// extended before entry and after exit), unwrapped across periodic boundaries. ONE pass over the
// frames (pathline_blocks.hpp: one frame block over the whole trajectory; several blocks on
// several processes give the same result); memory O(solvent molecules) for the unwrapping state
// plus O(extend_frames × solvent molecules) for the look-back ring plus the paths recorded. Smoothing (cos²) and clustering of
// the paths come later (docs/pathlines.md).
#include <cstddef>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "tessera/core/params.hpp"
#include "tessera/core/progress.hpp"
#include "tessera/core/status.hpp"
#include "tessera/mol/solvent/roi.hpp"
#include "tessera/mol/structure/molecule.hpp"
#include "tessera/mol/traj/trajectory.hpp"

namespace tessera::mol {

struct PathlineParams {
  std::size_t persist = 1;         // frames: keep only visits at least this long (1 = every visit)
  double extend_angstrom = 0.0;    // Å: extend each path before entry / after exit up to this path length (0 = off)
  std::size_t extend_frames = 0;   // frames: extend each path this many frames before entry / after exit
  std::size_t extend_max_frames = 100;  // frames: look-back limit when only extend_angstrom is given
  std::string solvent = "water";   // selection of the solvent atoms; one molecule per residue
};

inline const FieldTable<PathlineParams> pathline_fields{"pathlines", "Solvent pathlines (`tessera mol pathlines`, thesis §3.6.2)", {
    field<&PathlineParams::persist>("persist", range(1, 1000000), "frames", "keep only visits at least this many frames long"),
    field<&PathlineParams::extend_angstrom>("extend_angstrom", range(0.0, 1000.0), "Å", "extend paths before entry / after exit by this length").alias("--extend"),
    field<&PathlineParams::extend_frames>("extend_frames", range(0, 100000), "frames", "extend paths before entry / after exit by this many frames"),
    field<&PathlineParams::extend_max_frames>("extend_max_frames", range(1, 100000), "frames", "frame limit of an extension given in Å only"),
}};

/// One visit of one molecule and its path.
struct Pathline {
  std::size_t first_frame = 0, last_frame = 0;  // the visit: frames inside, 0-based inclusive
  std::size_t path_first_frame = 0;             // frame of positions[0] (≤ first_frame with extension)
  std::vector<glm::vec3> positions;             // Å, first atom, unwrapped, one per frame from path_first_frame
  double length_angstrom = 0.0;                 // path length of positions
  std::size_t frames() const { return last_frame - first_frame + 1; }
};

struct SolventPath {
  std::uint32_t residue = 0;       // index into Molecule::residues
  int resid = 0;
  std::string resname;
  std::vector<Pathline> visits;    // in time order, only those kept (≥ persist frames)
  double residence_ps = 0.0;       // sum of the visits' lengths × frame dt
  double path_length_angstrom = 0.0;  // sum of the visits' path lengths
};

struct PathlineResult {
  std::size_t frames = 0;          // frames read
  double frame_dt_ps = 0.0;        // time between frames 0 and 1 (0 for one frame)
  std::size_t solvent_molecules = 0;  // molecules the solvent selection picked
  std::size_t molecule_count = 0;  // distinct molecules with a kept visit
  std::size_t path_count = 0;      // kept visits
  std::size_t entries = 0;         // kept visits starting after frame 0 (the molecule came in)
  std::size_t exits = 0;           // kept visits ending before the last frame read (the molecule left)
  double mean_residence_ps = 0.0;  // mean kept visit length × frame dt
  std::vector<SolventPath> molecules;  // by residue index
  std::vector<std::string> warnings;   // e.g. the ROI lies outside the cell
  Status status;                   // ok, cancelled, invalid_input, or parse_error: paths up to the last good frame
};

/// Tracks every solvent molecule through the ROI in one pass over reader's frames. A molecule
/// is "inside" at a frame per Roi (geometric: its first atom; selection: any of its atoms).
/// Errors: no solvent in the structure, atom counts that differ (invalid_input, nothing tracked);
/// a frame that fails to read ends the pass (parse_error, paths up to the last good frame).
PathlineResult extract_pathlines(const Molecule& mol, TrajectoryReader& reader, const Roi& roi,
                                 const PathlineParams& params = {}, Progress& progress = Progress::none());

}  // namespace tessera::mol
