#pragma once
// RMSD over time: every frame fitted (Kabsch) to a reference frame on a selection, one value per
// frame, streamed through the reader (one frame in memory at a time).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "tessera/core/params.hpp"
#include "tessera/core/progress.hpp"
#include "tessera/core/status.hpp"
#include "tessera/mol/traj/trajectory.hpp"

namespace tessera::mol {

struct RmsdParams {
  std::vector<std::uint32_t> selection;  // atoms fitted and measured (empty: all); CLI default "backbone"
  std::size_t reference_frame = 0;       // frame of the same trajectory used as reference
  bool superimpose = true;               // false: RMSD of the coordinates as stored
};

inline const FieldTable<RmsdParams> rmsd_fields{"rmsd", "RMSD over time (`tessera mol rmsd`)", {
    field<&RmsdParams::reference_frame>("reference_frame", "", "frame (0-based) every frame is fitted to").alias("--ref"),
    field<&RmsdParams::superimpose>("superimpose", "", "Kabsch fit before measuring; false: coordinates as stored")
        .alias("!--no-fit"),
}};

struct RmsdResult {
  std::vector<double> rmsd_angstrom;  // one per frame read, Å
  std::vector<double> time_ps;        // time of each of those frames
  std::size_t atoms = 0;              // atoms in the selection
  Status status;                      // ok, cancelled, or the reader's damage warning / error
};

RmsdResult rmsd_over_time(TrajectoryReader& reader, const RmsdParams& params, Progress& progress);

}  // namespace tessera::mol
