// Multi-frame GROMACS GRO: per frame a title (may hold "t= <ps>" and "step= <n>"), the atom
// count, one fixed-column line per atom (positions from column 21, nm, field width taken from the
// spacing of the decimal points so high-precision files work) and the box line
// (v1x v2y v3z [v1y v1z v2x v2z v3x v3y], nm).
#include <string>

#include "io/traj/line_scanner.hpp"
#include "io/traj/indexed_reader.hpp"

namespace tessera::io::traj {
namespace {

class GroFramesReader final : public IndexedReader {
 public:
  GroFramesReader(const std::filesystem::path& path, const TrajectoryOpenOptions& opt) : IndexedReader(path) {
    open_index(opt, "gro", [this] { return scan(); }, "byte " + std::to_string(file_.size()) + ": no frame before the end of the file");
  }
  const char* format() const override { return "GRO"; }

  void read_frame(std::size_t i, mol::Frame& out) override {
    const std::uint64_t off = read_frame_bytes(i, text_).offset;
    std::string_view rest(text_);
    auto next_line = [&]() {
      std::size_t nl = rest.find('\n');
      std::string_view l = rest.substr(0, nl);
      rest.remove_prefix(nl == std::string_view::npos ? rest.size() : nl + 1);
      if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
      return l;
    };
    std::string_view title = next_line();
    out.index = i;
    out.time_ps = double(i);  // no time in the file: frame index x 1 ps (MDAnalysis convention)
    out.step = std::int64_t(i);
    if (auto t = title.find("t="); t != std::string_view::npos) {
      std::string_view v = trim(title.substr(t + 2));
      float f;
      if (parse_float(v.substr(0, v.find(' ')), f)) out.time_ps = f;
    }
    if (auto s = title.find("step="); s != std::string_view::npos) {
      std::string_view v = trim(title.substr(s + 5));
      long long n;
      if (parse_int(v.substr(0, v.find(' ')), n)) out.step = n;
    }
    next_line();  // atom count, checked by the scan
    out.positions.resize(atom_count());
    std::size_t width = 0;
    for (std::size_t a = 0; a < atom_count(); ++a) {
      std::string_view l = next_line();
      if (width == 0) {
        std::size_t d1 = l.find('.', 20), d2 = d1 == std::string_view::npos ? d1 : l.find('.', d1 + 1);
        width = d2 == std::string_view::npos ? 8 : d2 - d1;
      }
      float v[3];
      if (l.size() < 20 + 3 * width - 0 || !parse_float(l.substr(20, width), v[0]) ||
          !parse_float(l.substr(20 + width, width), v[1]) || !parse_float(l.substr(20 + 2 * width, width), v[2]))
        throw_frame_error(file_, i, off + std::uint64_t(l.data() - text_.data()),
                          "atom " + std::to_string(a + 1) + ": expected three coordinates from column 21, got \"" +
                              std::string(l) + "\"");
      out.positions[a] = {v[0] * 10.0f, v[1] * 10.0f, v[2] * 10.0f};
    }
    std::string_view boxl = next_line();
    float b[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
    int n = 0;
    for (std::string_view r = boxl; n < 9;) {
      r = trim(r);
      if (r.empty()) break;
      std::size_t sp = r.find_first_of(" \t");
      if (!parse_float(r.substr(0, sp), b[n]))
        throw_frame_error(file_, i, off + std::uint64_t(boxl.data() - text_.data()), "bad box line \"" + std::string(boxl) + "\"");
      ++n;
      if (sp == std::string_view::npos) break;
      r.remove_prefix(sp);
    }
    if (n != 3 && n != 9)
      throw_frame_error(file_, i, off + std::uint64_t(boxl.data() - text_.data()), "box line needs 3 or 9 numbers");
    out.box = mol::Box::from_vectors(glm::vec3(b[0], b[3], b[4]) * 10.0f, glm::vec3(b[5], b[1], b[6]) * 10.0f,
                                     glm::vec3(b[7], b[8], b[2]) * 10.0f);
    check_finite(i, off, out);
  }

 private:
  FrameIndex scan() const {
    FrameIndex index;
    LineScanner sc(file_);
    std::string_view l;
    std::uint64_t off = 0;
    for (;;) {
      const std::size_t frame = index.offsets.size();
      if (!sc.next(l, off)) break;
      if (trim(l).empty()) continue;  // blank lines between or after frames
      const std::uint64_t start = off;
      long long n = 0;
      std::string_view cnt;
      if (!sc.next(cnt, off) || !parse_int(cnt, n) || n <= 0) {
        mark_damage(index, file_, frame, start, "expected the atom count on the second line of the frame");
        break;
      }
      if (frame > 0 && std::uint64_t(n) != index.atom_count) {
        mark_damage(index, file_, frame, start, "atom count differs from frame 0");
        break;
      }
      long long k = 0;
      bool short_line = false;
      for (; k < n && sc.next(l, off); ++k)
        if (l.size() < 44) short_line = true;
      std::string_view boxl;
      if (k < n || short_line || !sc.next(boxl, off) || trim(boxl).empty()) {
        mark_damage(index, file_, frame, start, "file ends inside the frame (truncated)");
        break;
      }
      if (frame == 0) index.atom_count = std::uint64_t(n);
      index.offsets.push_back(start);
    }
    if (!index.offsets.empty()) index.offsets.push_back(index.damage.damaged ? index.damage.byte_offset : sc.position());
    return index;
  }

  std::string text_;
};

}  // namespace

std::unique_ptr<mol::TrajectoryReader> open_gro_frames(const std::filesystem::path& path, const TrajectoryOpenOptions& opt) {
  return std::make_unique<GroFramesReader>(path, opt);
}

}  // namespace tessera::io::traj
