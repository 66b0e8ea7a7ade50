// One pass = one frame block over the whole trajectory, stitched alone (pathline_blocks.hpp): the
// same code serves one process and many, so they cannot drift apart.
#include "tessera/mol/solvent/pathlines.hpp"

#include <utility>
#include <vector>

#include "tessera/mol/solvent/pathline_blocks.hpp"

namespace tessera::mol {

PathlineResult extract_pathlines(const Molecule& mol, TrajectoryReader& reader, const Roi& roi,
                                 const PathlineParams& params, Progress& progress) {
  std::vector<PathlineBlock> blocks;
  blocks.push_back(track_pathline_block(mol, reader, roi, params, {0, reader.frame_count()}, progress));
  return stitch_blocks(mol, params, std::move(blocks));
}

}  // namespace tessera::mol
