#pragma once
// What the readers over a frame-offset index share (XTC, TRR, multi-frame PDB and GRO): the index
// loaded from its cache or built by the format's scan, the counts it gives, reading one frame's
// bytes, and the scan of formats whose frame headers give each frame's size.
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <functional>
#include <string>

#include "io/traj/readers.hpp"

namespace tessera::io::traj {

class IndexedReader : public mol::TrajectoryReader {
 public:
  std::size_t frame_count() const final { return index_.frame_count(); }
  std::size_t atom_count() const final { return std::size_t(index_.atom_count); }

 protected:
  explicit IndexedReader(const std::filesystem::path& path) : file_(path) {}

  /// Loads the cached index or builds it with `scan`. A file without one readable frame is a
  /// ParseError: the scan's damage, or `empty` where the scan found none.
  void open_index(const TrajectoryOpenOptions& opt, const char* tag, const std::function<FrameIndex()>& scan,
                  const std::string& empty) {
    index_ = load_or_build_index(file_, opt, tag, scan);
    if (index_.frame_count() == 0) {
      // The damage message names the file for callers that print it alone; the ParseError
      // names it already (it read "flip.xtc: flip.xtc: frame 0 ...").
      std::string what = index_.damage.damaged ? index_.damage.message : empty;
      if (const std::string named = file_.name() + ": "; what.starts_with(named)) what.erase(0, named.size());
      throw ParseError(SourceLocation{file_.path().string()}, what);
    }
    damage_ = index_.damage;
  }

  struct FrameBytes {
    std::uint64_t offset;
    std::size_t size;
  };
  /// Reads frame i into `buf`, followed by `padding` zero bytes (the XTC decoder reads ahead).
  template <class Buffer>
  FrameBytes read_frame_bytes(std::size_t i, Buffer& buf, std::size_t padding = 0) const {
    const std::uint64_t off = index_.offsets.at(i);
    const std::size_t bytes = std::size_t(index_.offsets[i + 1] - off);
    buf.resize(bytes + padding);
    if (padding) std::memset(buf.data() + bytes, 0, padding);
    if (file_.read_at(off, buf.data(), bytes) != bytes) throw_frame_error(file_, i, off, "file ends inside the frame");
    return {off, bytes};
  }

  /// check_finite_box and check_finite_positions of frame i, read at `offset`.
  void check_finite(std::size_t i, std::uint64_t offset, const mol::Frame& f) const {
    check_finite_box(file_, i, offset, f.box);
    check_finite_positions(file_, i, offset, f.positions);
  }

  BinaryFile file_;
  FrameIndex index_;
};

/// What the header at the start of a frame says: its atom count and the whole frame's size in
/// bytes, or why it is no frame.
struct FrameHeader {
  std::uint64_t natoms = 0, bytes = 0;
  const char* error = nullptr;
};

/// The index scan of a format whose frame headers give the frame's size: reads the first
/// `HeaderBytes` at each frame (fewer at the end of the file), lets `header(bytes, have)` say
/// what they hold and jumps to the next frame, up to the end of the file or the first damage.
template <std::size_t HeaderBytes, class Header>
FrameIndex scan_frame_headers(const BinaryFile& file, Header&& header) {
  FrameIndex index;
  std::uint64_t off = 0;
  unsigned char h[HeaderBytes];
  while (off < file.size()) {
    const std::size_t have = file.read_at(off, h, sizeof h);
    const FrameHeader f = header(static_cast<const unsigned char*>(h), have);
    if (!accept_scanned_frame(index, file, off, f.natoms, f.bytes, f.error)) break;
    off += f.bytes;
  }
  index.offsets.push_back(off);
  if (index.offsets.size() == 1) index.offsets.clear();
  return index;
}

}  // namespace tessera::io::traj
