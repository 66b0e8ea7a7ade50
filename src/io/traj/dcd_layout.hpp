#pragma once
// The layout a DCD header announces: record markers, byte order, which records a frame holds and
// where frames start. A file made by concatenating DCDs holds several headers; each one starts a
// segment with its own layout (docs/trajectory.md, "Damaged files").
#include <cstddef>
#include <cstdint>
#include <vector>

#include "io/traj/binary_file.hpp"

namespace tessera::io::traj {

struct DcdLayout {
  std::uint64_t header_at = 0;       // byte offset of the header's first record marker
  int marker = 4;                    // record marker width, bytes (4 or 8)
  bool swap = false;                 // file byte order differs from this machine's
  bool has_cell = false, has_4d = false;
  std::int32_t istart = 0, nsavc = 1, nfixed = 0;
  double dt_ps = 0;                  // time between saved frames, ps
  std::size_t natoms = 0;
  std::vector<std::size_t> free;     // 0-based indices of the free atoms (nfixed > 0)
  std::uint64_t first_frame = 0;     // byte offset of frame 0 of this header
  std::uint64_t first_size = 0;      // bytes of frame 0 (all atoms)
  std::uint64_t other_size = 0;      // bytes of every later frame (free atoms only when nfixed > 0)

  /// Byte offset of frame k (0-based, of this header).
  std::uint64_t frame_offset(std::size_t k) const {
    return k == 0 ? first_frame : first_frame + first_size + std::uint64_t(k - 1) * other_size;
  }
  /// Payload length of the first record of frame k: the cell (48) or the X coordinates.
  std::uint64_t first_record_length(std::size_t k) const {
    if (has_cell) return 48;
    return 4 * std::uint64_t(k == 0 || nfixed == 0 ? natoms : free.size());
  }
};

/// Reads the record marker at p in the layout's width and byte order.
std::uint64_t dcd_marker(const DcdLayout& layout, const unsigned char* p);

/// True when bytes [at, at + 16) of the file open a DCD header: an 84-byte first record holding
/// "CORD", in either marker width or byte order.
bool dcd_header_starts_at(const BinaryFile& file, std::uint64_t at);

/// Parses the header whose first record starts at byte `at`. Throws ParseError naming the file and
/// the byte offset of the record that is wrong; counts are checked against the file size before
/// anything is allocated.
DcdLayout read_dcd_header(const BinaryFile& file, std::uint64_t at);

}  // namespace tessera::io::traj
