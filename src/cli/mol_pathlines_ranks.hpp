#pragma once
// tessera mol pathlines on the ranks of an mpirun job (docs/pathlines_mpi.md): rank r opens the
// trajectory itself and tracks frame block r; rank 0 gathers the encoded blocks and stitches.
#include <string>

#include "tessera/app/process_group.hpp"
#include "tessera/mol/solvent/pathlines.hpp"
#include "tessera/mol/solvent/roi.hpp"
#include "tessera/mol/structure/molecule.hpp"

namespace tessera::cli {

/// The stitched result on rank 0 (identical to one process's); an empty one on the others.
/// Any rank's failure (unreadable or damaged file, a frame that fails to decode) throws Error on
/// rank 0 with that rank's message and FailedElsewhere on the others. threads: decoding threads
/// per rank, 0 = this machine's cores shared among its ranks. A damaged file is refused even with
/// skip_bad_frames (the readable-frame scan belongs to one process).
mol::PathlineResult pathlines_on_ranks(ProcessGroup& group, const mol::Molecule& mol, const std::string& trajectory,
                                       const mol::Roi& roi, const mol::PathlineParams& params, int threads,
                                       bool skip_bad_frames);

}  // namespace tessera::cli
