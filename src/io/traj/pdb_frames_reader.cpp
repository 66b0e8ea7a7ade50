// Multi-frame PDB: frames are MODEL ... ENDMDL blocks, or, without MODEL records, blocks of
// ATOM/HETATM lines separated by END (chemfiles/VMD style). A frame without its own CRYST1 uses
// the one before the first frame (or in frame 0). Coordinates: columns 31-54, Å.
#include <string>

#include "io/traj/line_scanner.hpp"
#include "io/traj/indexed_reader.hpp"

namespace tessera::io::traj {
namespace {

bool is_atom(std::string_view l) { return l.rfind("ATOM  ", 0) == 0 || l.rfind("HETATM", 0) == 0 || l == "ATOM"; }
bool is_end(std::string_view l) {
  std::string_view r = trim(l.substr(0, 6));
  return r == "END" || r == "ENDMDL";
}

// CRYST1 a b c alpha beta gamma; the PDB placeholder 1 1 1 (no cell) counts as none, as in MDAnalysis.
bool parse_cryst1(std::string_view l, mol::Box& box) {
  if (l.rfind("CRYST1", 0) != 0 || l.size() < 54) return false;
  float v[6];
  const std::size_t at[6] = {6, 15, 24, 33, 40, 47}, w[6] = {9, 9, 9, 7, 7, 7};
  for (int k = 0; k < 6; ++k)
    if (!parse_float(l.substr(at[k], w[k]), v[k])) return false;
  box = {};
  if (v[0] <= 1.0f && v[1] <= 1.0f && v[2] <= 1.0f) return true;
  box.present = true;
  box.lengths = {v[0], v[1], v[2]};
  box.angles_deg = {v[3], v[4], v[5]};
  return true;
}

class PdbFramesReader final : public IndexedReader {
 public:
  PdbFramesReader(const std::filesystem::path& path, const TrajectoryOpenOptions& opt) : IndexedReader(path) {
    open_index(opt, "pdb", [this] { return scan(); },
               "byte " + std::to_string(file_.size()) + ": no ATOM/HETATM records before the end of the file");
    // The cell before the first frame applies to frames that carry none.
    if (index_.offsets[0] > 0) {
      LineScanner sc(file_);
      std::string_view l;
      std::uint64_t off;
      while (sc.next(l, off) && off < index_.offsets[0]) parse_cryst1(l, default_box_);
    }
    mol::Frame f0;
    read_frame(0, f0);
    if (!default_box_.present) default_box_ = f0.box;
  }
  const char* format() const override { return "PDB"; }

  void read_frame(std::size_t i, mol::Frame& out) override {
    const std::uint64_t off = read_frame_bytes(i, text_).offset;
    out.index = i;
    out.step = std::int64_t(i);
    out.time_ps = double(i);  // no time in the file: frame index x 1 ps (MDAnalysis convention)
    out.box = default_box_;
    out.positions.resize(atom_count());
    std::size_t a = 0;
    std::string_view rest(text_);
    std::size_t line_start = 0;
    while (!rest.empty()) {
      std::size_t nl = rest.find('\n');
      std::string_view l = rest.substr(0, nl);
      if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
      if (is_atom(l)) {
        if (a >= atom_count()) throw_frame_error(file_, i, off + line_start, "more atoms than frame 0");
        float x, y, z;
        if (l.size() < 54 || !parse_float(l.substr(30, 8), x) || !parse_float(l.substr(38, 8), y) ||
            !parse_float(l.substr(46, 8), z))
          throw_frame_error(file_, i, off + line_start,
                            "expected coordinates in columns 31-54, got \"" + std::string(l.substr(0, 60)) + "\"");
        out.positions[a++] = {x, y, z};
      } else {
        mol::Box b;
        if (parse_cryst1(l, b)) out.box = b;
      }
      if (nl == std::string_view::npos) break;
      rest.remove_prefix(nl + 1);
      line_start += nl + 1;
    }
    if (a != atom_count()) throw_frame_error(file_, i, off, "fewer atoms than frame 0");
    check_finite(i, off, out);
  }

 private:
  FrameIndex scan() const {
    FrameIndex index;
    LineScanner sc(file_);
    std::string_view l;
    std::uint64_t off = 0, seg_start = 0, seg_end = 0;
    std::uint64_t atoms = 0;
    bool seg_bad = false, stop = false;
    auto close = [&](std::uint64_t end) {
      if (atoms == 0 && !seg_bad) return;
      const std::size_t frame = index.offsets.size();
      if (seg_bad) mark_damage(index, file_, frame, seg_start, "an ATOM record is cut short (truncated)");
      else if (frame > 0 && atoms != index.atom_count)
        mark_damage(index, file_, frame, seg_start,
                    std::to_string(atoms) + " atoms instead of " + std::to_string(index.atom_count) + " (truncated?)");
      if (index.damage.damaged) { stop = true; return; }
      if (frame == 0) index.atom_count = atoms;
      index.offsets.push_back(seg_start);
      seg_end = end;
    };
    while (!stop && sc.next(l, off)) {
      if (l.rfind("MODEL", 0) == 0) {
        close(off);
        seg_start = off;
        atoms = 0;
        seg_bad = false;
      } else if (is_atom(l)) {
        ++atoms;
        if (l.size() < 54) seg_bad = true;
      } else if (is_end(l)) {
        close(sc.position());
        seg_start = sc.position();
        atoms = 0;
        seg_bad = false;
      }
    }
    if (!stop) close(file_.size());
    if (!index.offsets.empty()) index.offsets.push_back(seg_end);
    return index;
  }

  mol::Box default_box_;
  std::string text_;
};

}  // namespace

std::unique_ptr<mol::TrajectoryReader> open_pdb_frames(const std::filesystem::path& path, const TrajectoryOpenOptions& opt) {
  return std::make_unique<PdbFramesReader>(path, opt);
}

}  // namespace tessera::io::traj
