#include "tessera/mol/solvent/pathline_block_codec.hpp"

#include <cstdint>
#include <cstring>
#include <type_traits>

namespace tessera::mol {
namespace {

constexpr char kMagic[4] = {'T', 'P', 'B', '1'};

class Writer {
 public:
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  void put_text(const std::string& s) {
    put(std::uint64_t(s.size()));
    out_.append(s);
  }
  void put_points(const std::vector<glm::dvec3>& p) {
    put(std::uint64_t(p.size()));
    out_.append(reinterpret_cast<const char*>(p.data()), p.size() * sizeof(glm::dvec3));
  }
  std::string out_;
};

class Reader {
 public:
  explicit Reader(std::string_view in) : in_(in) {}
  template <class T>
  T get() {
    T v;
    need(sizeof(T));
    std::memcpy(&v, in_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return v;
  }
  std::string get_text() {
    const std::uint64_t n = get<std::uint64_t>();
    need(n);
    std::string s(in_.substr(at_, n));
    at_ += n;
    return s;
  }
  std::vector<glm::dvec3> get_points() {
    const std::uint64_t n = get<std::uint64_t>();
    if (n > (in_.size() - at_) / sizeof(glm::dvec3)) fail("a point count beyond the buffer");
    std::vector<glm::dvec3> p(n);
    std::memcpy(p.data(), in_.data() + at_, n * sizeof(glm::dvec3));
    at_ += n * sizeof(glm::dvec3);
    return p;
  }
  // A count of records at least `min_bytes` each: more than the buffer holds is damage, not a size.
  std::uint64_t get_count(std::size_t min_bytes) {
    const std::uint64_t n = get<std::uint64_t>();
    if (n > (in_.size() - at_) / min_bytes) fail("a record count beyond the buffer");
    return n;
  }
  bool done() const { return at_ == in_.size(); }
  [[noreturn]] void fail(const char* what) const {
    throw Error(StatusCode::invalid_input, std::string("pathline block: ").append(what).append(" at byte ").append(std::to_string(at_)));
  }

 private:
  void need(std::uint64_t n) const {
    if (n > in_.size() - at_) fail("truncated");
  }
  std::string_view in_;
  std::size_t at_ = 0;
};

}  // namespace

std::string encode_block(const PathlineBlock& b) {
  Writer w;
  w.out_.append(kMagic, 4);
  for (std::uint64_t v : {std::uint64_t(b.block.begin), std::uint64_t(b.block.end), std::uint64_t(b.frames),
                          std::uint64_t(b.solvent_molecules), std::uint64_t(b.frames_end), std::uint64_t(b.next_start)})
    w.put(v);
  w.put(b.time0_ps);
  w.put(b.time1_ps);
  w.put(std::int32_t(b.status.code));
  w.put_text(b.status.message);
  w.put(std::uint64_t(b.warnings.size()));
  for (const std::string& s : b.warnings) w.put_text(s);
  w.put_points(b.handoff);
  w.put(std::uint64_t(b.visits.size()));
  for (const PartialVisit& v : b.visits) {
    w.put(v.molecule);
    for (std::uint64_t x : {std::uint64_t(v.first_frame), std::uint64_t(v.last_frame), std::uint64_t(v.path_first_frame)}) w.put(x);
    w.put(std::uint8_t((v.open_start ? 1 : 0) | (v.open_end ? 2 : 0)));
    w.put(v.anchor);
    w.put_points(v.positions);
  }
  return std::move(w.out_);
}

PathlineBlock decode_block(std::string_view bytes) {
  Reader r(bytes);
  if (bytes.size() < 4 || std::memcmp(bytes.data(), kMagic, 4) != 0) r.fail("no TPB1 header");
  r.get<std::uint32_t>();
  PathlineBlock b;
  b.block.begin = r.get<std::uint64_t>();
  b.block.end = r.get<std::uint64_t>();
  b.frames = r.get<std::uint64_t>();
  b.solvent_molecules = r.get<std::uint64_t>();
  b.frames_end = r.get<std::uint64_t>();
  b.next_start = r.get<std::uint64_t>();
  b.time0_ps = r.get<double>();
  b.time1_ps = r.get<double>();
  const auto code = r.get<std::int32_t>();
  if (code < 0 || code > std::int32_t(StatusCode::internal)) r.fail("an unknown status code");
  b.status.code = StatusCode(code);
  b.status.message = r.get_text();
  const std::uint64_t warnings = r.get_count(sizeof(std::uint64_t));
  for (std::uint64_t k = 0; k < warnings; ++k) b.warnings.push_back(r.get_text());
  b.handoff = r.get_points();
  const std::uint64_t visits = r.get_count(4 + 3 * 8 + 1 + sizeof(glm::dvec3) + 8);
  b.visits.resize(visits);
  for (PartialVisit& v : b.visits) {
    v.molecule = r.get<std::uint32_t>();
    v.first_frame = r.get<std::uint64_t>();
    v.last_frame = r.get<std::uint64_t>();
    v.path_first_frame = r.get<std::uint64_t>();
    const auto flags = r.get<std::uint8_t>();
    v.open_start = flags & 1;
    v.open_end = flags & 2;
    v.anchor = r.get<glm::dvec3>();
    v.positions = r.get_points();
  }
  if (!r.done()) r.fail("trailing bytes");
  return b;
}

}  // namespace tessera::mol
