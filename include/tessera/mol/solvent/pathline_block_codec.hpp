#pragma once
// A PathlineBlock as a compact byte buffer, so processes can hand blocks to the one that
// stitches (tessera mol pathlines under mpirun). Native byte order and IEEE doubles: the
// processes of one job run the same binary on the same kind of machine. Positions stay doubles,
// which the bit-exact stitch needs (docs/pathlines_mpi.md).
#include <string>
#include <string_view>

#include "tessera/mol/solvent/pathline_blocks.hpp"

namespace tessera::mol {

/// The block as bytes: a "TPB1" header, the block's fields, its visits and handoff.
std::string encode_block(const PathlineBlock& block);

/// The block back. Throws Error(invalid_input) naming the byte offset when the buffer is not one
/// encode_block wrote (wrong header, truncated, counts beyond the buffer).
PathlineBlock decode_block(std::string_view bytes);

}  // namespace tessera::mol
