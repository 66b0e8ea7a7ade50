#pragma once
// RMSF per atom over a trajectory (thesis §3.4: protein flexibility, B-factors), in one streaming
// pass with Welford's running mean/variance, optionally after fitting each frame to a reference.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "tessera/core/color.hpp"
#include "tessera/core/params.hpp"
#include "tessera/core/progress.hpp"
#include "tessera/core/status.hpp"
#include "tessera/mol/traj/trajectory.hpp"

namespace tessera::mol {

struct RmsfParams {
  std::vector<std::uint32_t> atoms;          // atoms reported (empty: all)
  std::vector<std::uint32_t> fit_selection;  // fit each frame on these first (empty: no fit, as MDAnalysis RMSF)
  std::size_t reference_frame = 0;           // fit target frame
  bool fit_to_average = false;               // thesis §3.4: fit to frame, average, then fit every frame to
                                             // that average conformation (one extra pass)
  std::size_t first_frame = 0;               // frames [first_frame, last_frame) are used
  std::size_t last_frame = 0;                // 0 or beyond the end: to the last frame
};

inline const FieldTable<RmsfParams> rmsf_fields{"rmsf", "RMSF per atom (`tessera mol rmsf`)", {
    field<&RmsfParams::reference_frame>("reference_frame", "", "frame (0-based) the fit targets").alias("--ref"),
    field<&RmsfParams::fit_to_average>("fit_to_average", "",
                                       "with a fit selection: fit to the average conformation (thesis §3.4), one extra pass")
        .alias("--average"),
    field<&RmsfParams::first_frame>("first_frame", "", "first frame used (0-based)"),
    field<&RmsfParams::last_frame>("last_frame", "", "frames before this one are used; 0: to the end"),
}};

struct RmsfResult {
  std::vector<double> rmsf_angstrom;       // one per reported atom, Å
  std::vector<std::uint32_t> atoms;        // the reported atom indices
  std::size_t frames = 0;                  // frames averaged
  Status status;                           // ok, cancelled, or the reader's damage warning / error
};

RmsfResult rmsf(TrajectoryReader& reader, const RmsfParams& params, Progress& progress);

/// B-factor equivalent of an RMSF: B = 8 pi^2 / 3 * RMSF^2 (Å^2).
double rmsf_to_b_factor(double rmsf_angstrom);

/// RMSF as colours: blue (rigid, 0) - white - red (flexible, >= max_angstrom; 0: the maximum).
std::vector<Rgba> rmsf_colors(std::span<const double> rmsf_angstrom, double max_angstrom = 0);

}  // namespace tessera::mol
