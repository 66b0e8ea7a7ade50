// OFF and OBJ readers. Parsed here rather than through OpenMesh: its OFF reader trusts the header
// counts (quadratic time, wrong models) and can hang on CR-only line ends, its mesh kernel drops
// non-manifold faces, and its errors have no position. Every count is checked against the file.
#include <algorithm>
#include <filesystem>

#include "mesh_text.hpp"

namespace tessera::io::fe_detail {

fe::FeModel mesh_to_model(const MeshData& mesh, FeFormat format, const std::string& name) {
  fe::FeModel m;
  m.reserve(mesh.vertices.size(), mesh.face_sizes.size());
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) m.push_node(std::int64_t(v) + 1, mesh.vertices[v]);
  fe::Part part;
  part.id = 1;
  part.name = std::filesystem::path(name).stem().string();
  part.property = to_string(format);
  m.push_part(std::move(part));
  std::int64_t id = 1;
  std::size_t at = 0;
  for (const std::uint32_t n : mesh.face_sizes) {
    const std::int32_t* f = mesh.face_vertices.data() + at;
    at += n;
    if (n == 3 || n == 4) {
      m.push_shell(id++, 0, {f[0], f[1], f[2], n == 4 ? f[3] : -1}, n == 3 ? "TRIA" : "QUAD");
    } else {
      for (std::uint32_t k = 1; k + 1 < n; ++k) m.push_shell(id++, 0, {f[0], f[k], f[k + 1], -1}, "TRIA");
    }
  }
  m.finish_read(nullptr);
  return m;
}

fe::FeModel read_off(std::string_view text, const std::string& name, ReadContext& ctx) {
  LineCursor cur(text, name);
  std::vector<std::string_view> tok;
  std::string_view line;
  auto next_tokens = [&]() {  // next line with tokens; false at the end
    while (cur.next(line)) {
      split_blanks(line, tok);
      if (!tok.empty()) return true;
    }
    return false;
  };
  if (!next_tokens()) throw ParseError(SourceLocation{name, 1, 1}, "expected an OFF header, the file is empty");
  const std::string_view magic = tok[0];
  if (!magic.ends_with("OFF") || magic.size() > 6)
    cur.fail(tok[0], "expected the OFF header (OFF, COFF, NOFF, CNOFF, STOFF), got \"" + shorten_for_message(magic) + "\"");
  if (magic.find('4') != std::string_view::npos || magic.find('n') != std::string_view::npos)
    cur.fail(tok[0], "4D and n-dimensional OFF files are not supported");
  const std::string_view prefix = magic.substr(0, magic.size() - 3);
  const std::size_t vertex_extras = (prefix.find('N') != std::string_view::npos ? 3 : 0) + (prefix.find('C') != std::string_view::npos ? 4 : 0) +
                                    (prefix.find("ST") != std::string_view::npos ? 2 : 0);
  std::size_t first = 1;
  if (tok.size() > 1 && tok[1] == "BINARY") cur.fail(tok[1], "binary OFF is not supported (write it as text OFF)");
  if (tok.size() == 1) {
    if (!next_tokens()) throw ParseError(cur.end_location(), "expected the vertex and face counts after the OFF header, the file ends");
    first = 0;
  }
  if (tok.size() < first + 2) cur.fail(line, "expected the vertex and face counts (and optionally the edge count)");
  std::int64_t counts[2];
  const char* what[] = {"vertex", "face"};
  for (int k = 0; k < 2; ++k)
    if (!parse_count(tok[first + std::size_t(k)], counts[k]) || counts[k] < 0 || counts[k] > INT32_MAX)
      cur.fail(tok[first + std::size_t(k)], std::string("expected a ") + what[k] + " count between 0 and 2147483647, got \"" +
                                                 shorten_for_message(tok[first + std::size_t(k)]) + "\"");
  // The smallest vertex line is "0 0 0\n" (6 bytes), the smallest face "3 0 1 2\n" (8): a header
  // that asks for more than the rest of the file can hold is refused before anything is allocated.
  const std::uint64_t rest = text.size() - std::min(text.size(), cur.offset());
  const std::uint64_t need = std::uint64_t(counts[0]) * 6 + std::uint64_t(counts[1]) * 8;
  if (need > rest + 1)
    cur.fail(tok[first], "header says " + std::to_string(counts[0]) + " vertices and " + std::to_string(counts[1]) +
                             " faces, which need at least " + std::to_string(need) + " bytes; the rest of the file has " + std::to_string(rest));
  MeshData mesh;
  mesh.vertices.reserve(std::size_t(counts[0]));
  mesh.face_sizes.reserve(std::size_t(counts[1]));
  for (std::int64_t v = 0; v < counts[0]; ++v) {
    if (!next_tokens())
      throw ParseError(cur.end_location(), "expected " + std::to_string(counts[0]) + " vertices (header), the file ends after " + std::to_string(v));
    if (tok.size() < 3 || tok.size() > 3 + vertex_extras)
      cur.fail(tok[0], "vertex " + std::to_string(v + 1) + ": expected " + (vertex_extras ? "3 or more" : std::string("3")) + " numbers, got " +
                           std::to_string(tok.size()) + " (do the header counts match the file?)");
    glm::dvec3 p;
    for (int k = 0; k < 3; ++k) {
      const Num r = parse_number(tok[std::size_t(k)], p[k]);
      static const char* axes[] = {"x", "y", "z"};
      if (r == Num::nonfinite) p[k] = mesh_nonfinite(ctx, cur.at(tok[std::size_t(k)]), std::size_t(v), axes[k], tok[std::size_t(k)]);
      else if (r == Num::bad)
        cur.fail(tok[std::size_t(k)], "vertex " + std::to_string(v + 1) + ": expected a number for " + axes[k] + ", got \"" +
                                          shorten_for_message(tok[std::size_t(k)]) + "\"");
    }
    mesh.vertices.push_back(p);
  }
  for (std::int64_t f = 0; f < counts[1]; ++f) {
    if (!next_tokens())
      throw ParseError(cur.end_location(), "expected " + std::to_string(counts[1]) + " faces (header), the file ends after " + std::to_string(f));
    std::int64_t n;
    if (!parse_count(tok[0], n) || n < 3)
      cur.fail(tok[0], "face " + std::to_string(f + 1) + ": expected a corner count of 3 or more, got \"" + shorten_for_message(tok[0]) +
                           "\" (do the header counts match the file?)");
    if (std::int64_t(tok.size()) < n + 1 || std::int64_t(tok.size()) > n + 1 + 4)
      cur.fail(tok[0], "face " + std::to_string(f + 1) + ": expected " + std::to_string(n) + " vertex indices (and at most 4 colour values), got " +
                           std::to_string(tok.size() - 1) + " values");
    for (std::int64_t k = 0; k < n; ++k) {
      std::int64_t i;
      const auto& t = tok[std::size_t(k + 1)];
      if (!parse_count(t, i) || i < 0 || i >= counts[0])
        cur.fail(t, "face " + std::to_string(f + 1) + ": expected a vertex index between 0 and " + std::to_string(counts[0] - 1) + ", got \"" +
                        shorten_for_message(t) + "\"");
      mesh.face_vertices.push_back(std::int32_t(i));
    }
    mesh.face_sizes.push_back(std::uint32_t(n));
  }
  if (next_tokens())
    cur.fail(tok[0], "more data after the " + std::to_string(counts[1]) + " faces the header announces (do the header counts match the file?)");
  return mesh_to_model(mesh, FeFormat::off, name);
}

fe::FeModel read_obj(std::string_view text, const std::string& name, ReadContext& ctx) {
  LineCursor cur(text, name);
  std::vector<std::string_view> tok;
  std::string_view line;
  MeshData mesh;
  struct Pending { std::int64_t index; int line, column; };
  std::vector<Pending> pending;  // positive indices may name vertices defined later: checked at the end
  while (cur.next(line)) {
    // A line ending in '\' continues on the next one.
    std::string joined;
    while (!line.empty() && line.back() == '\\') {
      joined.append(line.substr(0, line.size() - 1));
      joined += ' ';
      if (!cur.next(line)) { line = {}; break; }
    }
    if (!joined.empty()) { joined.append(line); line = joined; }
    split_blanks(line, tok);
    if (tok.empty()) continue;
    const std::string_view kw = tok[0];
    if (!printable_ascii(kw)) cur.fail(kw, "expected an OBJ statement (v, f, vt, vn, g, o, ...), got \"" + shorten_for_message(kw) + "\"");
    if (kw == "v") {
      if (tok.size() != 4 && tok.size() != 5 && tok.size() != 7 && tok.size() != 8)
        cur.fail(kw, "vertex " + std::to_string(mesh.vertices.size() + 1) + ": expected x y z [w] or x y z r g b, got " + std::to_string(tok.size() - 1) + " values");
      glm::dvec3 p;
      static const char* axes[] = {"x", "y", "z"};
      for (int k = 0; k < 3; ++k) {
        const auto& t = tok[std::size_t(k + 1)];
        const Num r = parse_number(t, p[k]);
        if (r == Num::nonfinite) p[k] = mesh_nonfinite(ctx, cur.at(t), mesh.vertices.size(), axes[k], t);
        else if (r == Num::bad) cur.fail(t, "vertex " + std::to_string(mesh.vertices.size() + 1) + ": expected a number for " + axes[k] + ", got \"" + shorten_for_message(t) + "\"");
      }
      for (std::size_t k = 4; k < tok.size(); ++k) {
        double x;
        if (parse_number(tok[k], x) == Num::bad) cur.fail(tok[k], "vertex " + std::to_string(mesh.vertices.size() + 1) + ": expected a number, got \"" + shorten_for_message(tok[k]) + "\"");
      }
      mesh.vertices.push_back(p);
    } else if (kw == "f" || kw == "fo") {
      if (tok.size() < 4) cur.fail(kw, "face: expected at least 3 vertices, got " + std::to_string(tok.size() - 1));
      for (std::size_t k = 1; k < tok.size(); ++k) {
        const std::string_view t = tok[k];
        const std::string_view v = t.substr(0, t.find('/'));
        std::int64_t i;
        if (!parse_count(v, i) || i == 0) cur.fail(t, "face: expected a vertex index (1-based, or negative from the end), got \"" + shorten_for_message(t) + "\"");
        if (i < 0) {
          if (-i > std::int64_t(mesh.vertices.size()))
            cur.fail(t, "face: relative vertex index " + std::to_string(i) + " goes before the first vertex (" + std::to_string(mesh.vertices.size()) + " defined so far)");
          i = std::int64_t(mesh.vertices.size()) + i;
        } else {
          if (i > INT32_MAX) cur.fail(t, "face: vertex index " + shorten_for_message(v) + " is larger than any mesh tessera can hold");
          pending.push_back({i, cur.line(), cur.at(t).column});
          i = i - 1;
        }
        mesh.face_vertices.push_back(std::int32_t(i));
      }
      mesh.face_sizes.push_back(std::uint32_t(tok.size() - 1));
    }
    // vt, vn, vp, g, o, s, usemtl, mtllib, l, p and the free-form statements hold nothing for a shell model.
  }
  for (const auto& p : pending)
    if (p.index > std::int64_t(mesh.vertices.size()))
      throw ParseError(SourceLocation{name, p.line, p.column},
                       "face: vertex " + std::to_string(p.index) + " is not defined (the file has " + std::to_string(mesh.vertices.size()) + " vertices)");
  return mesh_to_model(mesh, FeFormat::obj, name);
}

fe::FeModel read_mesh(std::string_view bytes, FeFormat format, const std::string& name, ReadContext& ctx) {
  switch (format) {
    case FeFormat::off: return read_off(bytes, name, ctx);
    case FeFormat::obj: return read_obj(bytes, name, ctx);
    case FeFormat::ply: return read_ply(bytes, name, ctx);
    case FeFormat::stl: return read_stl(bytes, name, ctx);
    default: throw Error(StatusCode::internal, "read_mesh: not a mesh format");
  }
}

}  // namespace tessera::io::fe_detail
