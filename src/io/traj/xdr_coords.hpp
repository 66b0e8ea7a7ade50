#pragma once
// Decoder for the XTC compressed-coordinate block (Frans van Hoesel's xdr3dfcoord scheme, as
// written by GROMACS). Own implementation: errors come back as exceptions, never exit().
#include <cstddef>
#include <cstdint>

namespace tessera::io::traj {

/// Bytes after the compressed block the decoder may touch: one loop iteration (a large atom and a
/// run of up to 10 small ones, <= 111 bytes) can pass the end before the overrun check fires.
inline constexpr std::size_t kXtcPadding = 256;

struct XtcCompressedHeader {
  float precision = 0;   // integer units per nm
  std::int32_t minint[3]{}, maxint[3]{};
  std::int32_t smallidx = 0;
};

/// Decodes `natoms` atoms from `data` (`size` bytes, followed by at least kXtcPadding readable padding
/// bytes) into out_xyz (3*natoms floats), scaled by `scale` per integer unit (10/precision for Å).
/// Returns an empty string on success, else what went wrong (bit stream overrun, bad sizes).
const char* decode_xtc_coords(const XtcCompressedHeader& header, const unsigned char* data, std::size_t size,
                              std::size_t natoms, float scale, float* out_xyz);

}  // namespace tessera::io::traj
