// PLY (ASCII and binary) and STL (ASCII and binary) readers. Header counts are checked against the
// bytes that follow before anything is allocated; binary errors say "file: byte N", text errors
// "file:line:col".
#include <algorithm>
#include <bit>
#include <cstring>
#include <unordered_map>

#include "mesh_text.hpp"

namespace tessera::io::fe_detail {
namespace {

/// Whitespace-separated tokens of a text body, with their line and column.
class TokenCursor {
 public:
  TokenCursor(std::string_view text, std::string name, int first_line) : t_(text), name_(std::move(name)), line_(first_line) {}
  bool next(std::string_view& tok) {
    while (pos_ < t_.size()) {
      const char c = t_[pos_];
      if (c == '\n' || (c == '\r' && (pos_ + 1 >= t_.size() || t_[pos_ + 1] != '\n'))) { ++line_; line_start_ = pos_ + 1; }
      else if (c != ' ' && c != '\t' && c != '\r' && c != '\f' && c != '\v') break;
      ++pos_;
    }
    if (pos_ >= t_.size()) return false;
    std::size_t e = pos_;
    while (e < t_.size() && t_[e] != ' ' && t_[e] != '\t' && t_[e] != '\r' && t_[e] != '\n' && t_[e] != '\f' && t_[e] != '\v') ++e;
    tok = t_.substr(pos_, e - pos_);
    tok_line_ = line_;
    tok_col_ = int(pos_ - line_start_) + 1;
    pos_ = e;
    return true;
  }
  void skip_line() {
    while (pos_ < t_.size() && t_[pos_] != '\n' && t_[pos_] != '\r') ++pos_;
  }
  SourceLocation at() const { return {name_, tok_line_, tok_col_}; }
  SourceLocation end() const { return {name_, line_, int(pos_ - line_start_) + 1}; }
  [[noreturn]] void fail(const std::string& what) const { throw ParseError(at(), what); }
  [[noreturn]] void fail_end(const std::string& what) const { throw ParseError(end(), what); }

 private:
  std::string_view t_;
  std::string name_;
  std::size_t pos_ = 0, line_start_ = 0;
  int line_, tok_line_ = 0, tok_col_ = 0;
};

[[noreturn]] void fail_byte(const std::string& name, std::uint64_t byte, const std::string& what) {
  throw ParseError(SourceLocation{name, 0, 0}, "byte " + std::to_string(byte) + ": " + what);
}

// ---- PLY ----

enum class PlyType { none, i8, u8, i16, u16, i32, u32, f32, f64 };

PlyType ply_type(std::string_view s) {
  if (s == "char" || s == "int8") return PlyType::i8;
  if (s == "uchar" || s == "uint8") return PlyType::u8;
  if (s == "short" || s == "int16") return PlyType::i16;
  if (s == "ushort" || s == "uint16") return PlyType::u16;
  if (s == "int" || s == "int32") return PlyType::i32;
  if (s == "uint" || s == "uint32") return PlyType::u32;
  if (s == "float" || s == "float32") return PlyType::f32;
  if (s == "double" || s == "float64") return PlyType::f64;
  return PlyType::none;
}
std::size_t ply_size(PlyType t) {
  switch (t) {
    case PlyType::i8: case PlyType::u8: return 1;
    case PlyType::i16: case PlyType::u16: return 2;
    case PlyType::i32: case PlyType::u32: case PlyType::f32: return 4;
    case PlyType::f64: return 8;
    default: return 0;
  }
}

struct PlyProp {
  std::string name;
  PlyType type = PlyType::none, count_type = PlyType::none;  // count_type set for lists
};
struct PlyElement {
  std::string name;
  std::int64_t count = 0;
  std::vector<PlyProp> props;
};

double load(PlyType t, const char* p, bool big) {
  unsigned char b[8];
  const std::size_t n = ply_size(t);
  std::memcpy(b, p, n);
  if (big != (std::endian::native == std::endian::big)) std::reverse(b, b + n);
  switch (t) {
    case PlyType::i8: { std::int8_t v; std::memcpy(&v, b, 1); return v; }
    case PlyType::u8: return b[0];
    case PlyType::i16: { std::int16_t v; std::memcpy(&v, b, 2); return v; }
    case PlyType::u16: { std::uint16_t v; std::memcpy(&v, b, 2); return v; }
    case PlyType::i32: { std::int32_t v; std::memcpy(&v, b, 4); return v; }
    case PlyType::u32: { std::uint32_t v; std::memcpy(&v, b, 4); return v; }
    case PlyType::f32: { float v; std::memcpy(&v, b, 4); return v; }
    case PlyType::f64: { double v; std::memcpy(&v, b, 8); return v; }
    default: return 0;
  }
}

}  // namespace

fe::FeModel read_ply(std::string_view bytes, const std::string& name, ReadContext& ctx) {
  LineCursor cur(bytes, name);
  std::string_view line;
  std::vector<std::string_view> tok;
  if (!cur.next(line) || line != "ply") throw ParseError(SourceLocation{name, 1, 1}, "expected \"ply\" on the first line");
  enum class Fmt { none, ascii, little, big } fmt = Fmt::none;
  std::vector<PlyElement> elems;
  bool ended = false;
  while (cur.next(line)) {
    if (cur.line() > 10000) cur.fail(line, "PLY header longer than 10000 lines");
    split_blanks(line, tok, false);
    if (tok.empty()) continue;
    if (tok[0] == "end_header") { ended = true; break; }
    if (tok[0] == "comment" || tok[0] == "obj_info") continue;
    if (tok[0] == "format") {
      if (tok.size() != 3) cur.fail(tok[0], "expected \"format ascii|binary_little_endian|binary_big_endian 1.0\"");
      fmt = tok[1] == "ascii" ? Fmt::ascii : tok[1] == "binary_little_endian" ? Fmt::little : tok[1] == "binary_big_endian" ? Fmt::big : Fmt::none;
      if (fmt == Fmt::none) cur.fail(tok[1], "expected ascii, binary_little_endian or binary_big_endian, got \"" + shorten_for_message(tok[1]) + "\"");
    } else if (tok[0] == "element") {
      std::int64_t n;
      if (tok.size() != 3) cur.fail(tok[0], "expected \"element NAME COUNT\"");
      if (!parse_count(tok[2], n) || n < 0 || n > INT32_MAX)
        cur.fail(tok[2], "element " + shorten_for_message(tok[1]) + ": expected a count between 0 and 2147483647, got \"" + shorten_for_message(tok[2]) + "\"");
      elems.push_back({std::string(tok[1]), n, {}});
    } else if (tok[0] == "property") {
      if (elems.empty()) cur.fail(tok[0], "property before any element");
      PlyProp p;
      if (tok.size() == 5 && tok[1] == "list") {
        p.count_type = ply_type(tok[2]);
        p.type = ply_type(tok[3]);
        p.name = tok[4];
        if (p.count_type == PlyType::none || p.count_type == PlyType::f32 || p.count_type == PlyType::f64 || p.type == PlyType::none)
          cur.fail(tok[2], "expected an integer count type and a value type for the list");
      } else if (tok.size() == 3) {
        p.type = ply_type(tok[1]);
        p.name = tok[2];
        if (p.type == PlyType::none) cur.fail(tok[1], "unknown property type \"" + shorten_for_message(tok[1]) + "\"");
      } else {
        cur.fail(tok[0], "expected \"property TYPE NAME\" or \"property list COUNT_TYPE TYPE NAME\"");
      }
      elems.back().props.push_back(std::move(p));
    } else {
      cur.fail(tok[0], "unknown PLY header line \"" + shorten_for_message(tok[0]) + "\"");
    }
  }
  if (!ended) throw ParseError(cur.end_location(), "the PLY header has no end_header line");
  if (fmt == Fmt::none) throw ParseError(SourceLocation{name, 2, 1}, "the PLY header has no format line");
  const std::size_t body = cur.offset();
  const std::uint64_t rest = bytes.size() - std::min(bytes.size(), body);

  const PlyElement* vertex_el = nullptr;
  const PlyElement* face_el = nullptr;
  int xi[3] = {-1, -1, -1}, fi = -1;
  std::uint64_t need = 0;
  for (const auto& e : elems) {
    std::uint64_t per = 0;
    for (const auto& p : e.props) per += fmt == Fmt::ascii ? 2 : ply_size(p.count_type != PlyType::none ? p.count_type : p.type);
    need += per * std::uint64_t(e.count);
    if (e.name == "vertex") {
      vertex_el = &e;
      for (std::size_t k = 0; k < e.props.size(); ++k)
        for (int a = 0; a < 3; ++a)
          if (e.props[k].name == std::string(1, char('x' + a)) && e.props[k].count_type == PlyType::none) xi[a] = int(k);
    }
    if (e.name == "face") {
      face_el = &e;
      for (std::size_t k = 0; k < e.props.size(); ++k)
        if ((e.props[k].name == "vertex_indices" || e.props[k].name == "vertex_index") && e.props[k].count_type != PlyType::none) fi = int(k);
    }
  }
  if (need > rest + 1)
    throw ParseError(SourceLocation{name, cur.line(), 1}, "header announces elements that need at least " + std::to_string(need) +
                                                               " bytes; the file has " + std::to_string(rest) + " after the header");
  if (vertex_el && (xi[0] < 0 || xi[1] < 0 || xi[2] < 0)) throw ParseError(SourceLocation{name, 1, 1}, "element vertex has no x, y and z properties");
  if (face_el && fi < 0) throw ParseError(SourceLocation{name, 1, 1}, "element face has no vertex_indices list");

  MeshData mesh;
  const std::int64_t nv = vertex_el ? vertex_el->count : 0;
  mesh.vertices.reserve(std::size_t(nv));
  if (face_el) mesh.face_sizes.reserve(std::size_t(face_el->count));
  std::vector<double> values;
  const bool ascii = fmt == Fmt::ascii, big = fmt == Fmt::big;
  TokenCursor tc(bytes.substr(body), name, cur.line() + 1);
  std::uint64_t at = body;
  auto value = [&](PlyType t, const char* what) -> double {
    if (ascii) {
      std::string_view s;
      if (!tc.next(s)) tc.fail_end(std::string("expected ") + what + ", the file ends");
      double v;
      const Num r = parse_number(s, v);
      if (r == Num::bad) tc.fail(std::string("expected ") + what + ", got \"" + shorten_for_message(s) + "\"");
      if (r == Num::nonfinite) return std::nan("");
      if (t != PlyType::f32 && t != PlyType::f64 && v != std::floor(v)) tc.fail(std::string("expected an integer for ") + what + ", got \"" + shorten_for_message(s) + "\"");
      return v;
    }
    const std::size_t n = ply_size(t);
    if (at + n > bytes.size()) fail_byte(name, at, std::string("expected ") + what + ", the file ends");
    const double v = load(t, bytes.data() + at, big);
    at += n;
    return v;
  };
  for (const auto& e : elems) {
    const bool is_v = &e == vertex_el, is_f = &e == face_el;
    for (std::int64_t i = 0; i < e.count; ++i) {
      const std::uint64_t elem_at = at;
      for (std::size_t k = 0; k < e.props.size(); ++k) {
        const auto& p = e.props[k];
        if (p.count_type == PlyType::none) {
          const double v = value(p.type, "a property value");
          if (is_v) {
            for (int a = 0; a < 3; ++a)
              if (int(k) == xi[a]) {
                if (a == 0) mesh.vertices.emplace_back(0.0);
                double c = v;
                if (!std::isfinite(v)) {
                  static const char* axes[] = {"x", "y", "z"};
                  const SourceLocation where = ascii ? tc.at() : SourceLocation{name, 0, 0};
                  c = mesh_nonfinite(ctx, ascii ? where : SourceLocation{name + ": byte " + std::to_string(elem_at), 0, 0}, std::size_t(i), axes[a], "nan/inf");
                }
                mesh.vertices.back()[a] = c;
              }
          }
          continue;
        }
        const double cnt = value(p.count_type, "a list length");
        if (!(cnt >= 0 && cnt <= 1e6) || (!ascii && std::uint64_t(cnt) * ply_size(p.type) > bytes.size() - std::min<std::uint64_t>(at, bytes.size()))) {
          const std::string what = e.name + " " + std::to_string(i + 1) + ": list length " + std::to_string(std::int64_t(cnt)) + " does not fit the file";
          if (ascii) tc.fail(what);
          fail_byte(name, elem_at, what);
        }
        const std::size_t n = std::size_t(cnt);
        if (is_f && int(k) == fi) {
          if (n < 3) {
            const std::string what = "face " + std::to_string(i + 1) + ": expected 3 or more vertex indices, got " + std::to_string(n);
            if (ascii) tc.fail(what);
            fail_byte(name, elem_at, what);
          }
          for (std::size_t c = 0; c < n; ++c) {
            const double v = value(p.type, "a vertex index");
            if (!(v >= 0 && v < double(nv)) || v != std::floor(v)) {
              const std::string what = "face " + std::to_string(i + 1) + ": vertex index " + std::to_string(v) + " is not between 0 and " + std::to_string(nv - 1);
              if (ascii) tc.fail(what);
              fail_byte(name, elem_at, what);
            }
            mesh.face_vertices.push_back(std::int32_t(v));
          }
          mesh.face_sizes.push_back(std::uint32_t(n));
        } else {
          for (std::size_t c = 0; c < n; ++c) value(p.type, "a list value");
        }
      }
    }
  }
  if (ascii) {
    std::string_view s;
    if (tc.next(s)) tc.fail("more data after the elements the header announces (do the counts match the file?)");
  } else if (at != bytes.size()) {
    fail_byte(name, at, std::to_string(bytes.size() - at) + " bytes after the elements the header announces (do the counts match the file?)");
  }
  return mesh_to_model(mesh, FeFormat::ply, name);
}

// ---- STL ----

namespace {

struct KeyHash {
  std::size_t operator()(const std::array<std::uint64_t, 3>& k) const {
    return std::size_t(k[0] * 0x9E3779B97F4A7C15ull ^ (k[1] + 0x632BE59BD9B4E019ull) * 0xBF58476D1CE4E5B9ull ^ k[2] * 0x94D049BB133111EBull);
  }
};

/// Identical corners become one node (an STL stores each triangle's corners separately).
class VertexMerger {
 public:
  explicit VertexMerger(MeshData& mesh) : mesh_(mesh) {}
  std::int32_t add(glm::dvec3 p) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {  // never merged: dropped later
      mesh_.vertices.push_back(p);
      return std::int32_t(mesh_.vertices.size() - 1);
    }
    std::array<std::uint64_t, 3> key;
    for (int k = 0; k < 3; ++k) key[std::size_t(k)] = std::bit_cast<std::uint64_t>(p[k] == 0.0 ? 0.0 : p[k]);
    auto [it, fresh] = index_.emplace(key, std::int32_t(mesh_.vertices.size()));
    if (fresh) mesh_.vertices.push_back(p);
    return it->second;
  }

 private:
  MeshData& mesh_;
  std::unordered_map<std::array<std::uint64_t, 3>, std::int32_t, KeyHash> index_;
};

fe::FeModel read_stl_binary(std::string_view b, const std::string& name, ReadContext& ctx) {
  std::uint32_t n;
  std::memcpy(&n, b.data() + 80, 4);
  MeshData mesh;
  mesh.vertices.reserve(std::size_t(n) / 2 + 3);
  mesh.face_sizes.reserve(n);
  VertexMerger merge(mesh);
  for (std::uint32_t t = 0; t < n; ++t) {
    const std::uint64_t at = 84 + 50ull * t;
    for (int k = 0; k < 3; ++k) {
      float v[3];
      std::memcpy(v, b.data() + at + 12 + 12 * k, 12);
      glm::dvec3 p(v[0], v[1], v[2]);
      for (int a = 0; a < 3; ++a)
        if (!std::isfinite(v[a])) {
          static const char* axes[] = {"x", "y", "z"};
          p[a] = mesh_nonfinite(ctx, SourceLocation{name + ": byte " + std::to_string(at + 12 + 12 * k + 4 * a) + ": triangle " + std::to_string(t + 1), 0, 0},
                                std::size_t(k), axes[a], std::to_string(v[a]));
        }
      mesh.face_vertices.push_back(merge.add(p));
    }
    mesh.face_sizes.push_back(3);
  }
  return mesh_to_model(mesh, FeFormat::stl, name);
}

fe::FeModel read_stl_ascii(std::string_view b, const std::string& name, ReadContext& ctx) {
  TokenCursor tc(b, name, 1);
  std::string_view s;
  MeshData mesh;
  VertexMerger merge(mesh);
  auto expect = [&](std::string_view word) {
    if (!tc.next(s)) tc.fail_end("expected \"" + std::string(word) + "\", the file ends");
    if (s != word) tc.fail("expected \"" + std::string(word) + "\", got \"" + shorten_for_message(s) + "\"");
  };
  auto number = [&](const char* what, bool vertex) {
    if (!tc.next(s)) tc.fail_end(std::string("expected ") + what + ", the file ends");
    double v;
    const Num r = parse_number(s, v);
    if (r == Num::bad) tc.fail(std::string("expected ") + what + ", got \"" + shorten_for_message(s) + "\"");
    if (r == Num::nonfinite) return vertex ? mesh_nonfinite(ctx, tc.at(), mesh.vertices.size(), what, s) : 0.0;
    return v;
  };
  std::size_t solids = 0;
  while (tc.next(s)) {
    if (s != "solid") tc.fail("expected \"solid\", got \"" + shorten_for_message(s) + "\"");
    ++solids;
    tc.skip_line();  // the solid's name
    for (;;) {
      if (!tc.next(s)) tc.fail_end("expected \"facet\" or \"endsolid\", the file ends (cut short?)");
      if (s == "endsolid") { tc.skip_line(); break; }
      if (s != "facet") tc.fail("expected \"facet\" or \"endsolid\", got \"" + shorten_for_message(s) + "\"");
      expect("normal");
      for (int k = 0; k < 3; ++k) number("a normal component", false);
      expect("outer");
      expect("loop");
      for (int k = 0; k < 3; ++k) {
        expect("vertex");
        glm::dvec3 p;
        p.x = number("x", true);
        p.y = number("y", true);
        p.z = number("z", true);
        mesh.face_vertices.push_back(merge.add(p));
      }
      expect("endloop");
      expect("endfacet");
      mesh.face_sizes.push_back(3);
    }
  }
  if (solids == 0) throw ParseError(SourceLocation{name, 1, 1}, "expected \"solid\", the file is empty");
  return mesh_to_model(mesh, FeFormat::stl, name);
}

}  // namespace

fe::FeModel read_stl(std::string_view b, const std::string& name, ReadContext& ctx) {
  if (b.size() >= 84) {
    std::uint32_t n;
    std::memcpy(&n, b.data() + 80, 4);
    if (84 + 50ull * n == b.size()) return read_stl_binary(b, name, ctx);
  }
  std::size_t i = 0;
  while (i < b.size() && (b[i] == ' ' || b[i] == '\t' || b[i] == '\r' || b[i] == '\n')) ++i;
  const bool text = b.substr(i).starts_with("solid") && std::memchr(b.data(), 0, std::min<std::size_t>(b.size(), 84)) == nullptr;
  if (text) return read_stl_ascii(b, name, ctx);
  if (b.size() < 84)
    throw ParseError(SourceLocation{name, 0, 0}, "expected an STL file (text starting with \"solid\", or binary with an 84-byte header); the file has " +
                                                     std::to_string(b.size()) + " bytes");
  std::uint32_t n;
  std::memcpy(&n, b.data() + 80, 4);
  throw ParseError(SourceLocation{name, 0, 0}, "byte 80: binary STL header says " + std::to_string(n) + " triangles, which need " +
                                                   std::to_string(84 + 50ull * n) + " bytes; the file has " + std::to_string(b.size()));
}

}  // namespace tessera::io::fe_detail
