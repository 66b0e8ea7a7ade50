#pragma once
// Shared pieces of the mesh readers: a line cursor that accepts LF, CRLF and CR-only line ends
// and locates messages as file:line:col, number parsing that tells "not a number" from "not
// finite", and the conversion of read vertices and faces into an FeModel.
#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "formats.hpp"
#include "tessera/io/input_file.hpp"

namespace tessera::io::fe_detail {

class LineCursor {
 public:
  LineCursor(std::string_view text, std::string name) : t_(text), name_(std::move(name)) {}
  /// The next line without its end; false at the end of the text.
  bool next(std::string_view& line) {
    if (pos_ >= t_.size()) return false;
    start_ = pos_;
    std::size_t e = pos_;
    while (e < t_.size() && t_[e] != '\n' && t_[e] != '\r') ++e;
    line = t_.substr(pos_, e - pos_);
    if (line.size() > max_line_bytes)
      throw ParseError(SourceLocation{name_, line_ + 1, 1}, "line of " + std::to_string(line.size()) + " bytes is over the limit of " +
                                                                 std::to_string(max_line_bytes) + " bytes");
    if (e < t_.size() && t_[e] == '\r' && e + 1 < t_.size() && t_[e + 1] == '\n') ++e;
    pos_ = e + 1;
    ++line_;
    return true;
  }
  int line() const { return line_; }
  std::size_t offset() const { return pos_; }  // start of what next() reads
  const std::string& name() const { return name_; }
  SourceLocation at(std::string_view within_line) const {
    return {name_, line_, int(within_line.data() - (t_.data() + start_)) + 1};
  }
  SourceLocation end_location() const { return {name_, line_ + 1, 1}; }
  [[noreturn]] void fail(std::string_view within_line, const std::string& what) const { throw ParseError(at(within_line), what); }

 private:
  std::string_view t_;
  std::string name_;
  std::size_t pos_ = 0, start_ = 0;
  int line_ = 0;
};

/// Splits on blanks (space, tab, form feed, NUL-free); a '#' starts a comment.
inline void split_blanks(std::string_view l, std::vector<std::string_view>& out, bool hash_comments = true) {
  out.clear();
  std::size_t i = 0;
  while (i < l.size()) {
    while (i < l.size() && (l[i] == ' ' || l[i] == '\t' || l[i] == '\f' || l[i] == '\v')) ++i;
    if (i >= l.size() || (hash_comments && l[i] == '#')) break;
    std::size_t e = i;
    while (e < l.size() && l[e] != ' ' && l[e] != '\t' && l[e] != '\f' && l[e] != '\v' && !(hash_comments && l[e] == '#')) ++e;
    out.push_back(l.substr(i, e - i));
    i = e;
  }
}

enum class Num { ok, bad, nonfinite };
inline Num parse_number(std::string_view s, double& out) {
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  if (s.empty()) return Num::bad;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  if (p != s.data() + s.size()) return Num::bad;
  if (ec == std::errc::result_out_of_range) return is_nonfinite_number(s) ? Num::nonfinite : Num::bad;
  if (ec != std::errc()) return Num::bad;
  return std::isfinite(out) ? Num::ok : Num::nonfinite;
}
inline bool parse_count(std::string_view s, std::int64_t& out) {
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && p == s.data() + s.size() && !s.empty();
}

/// Vertices and faces as read (indices 0-based, already checked against the vertex count).
struct MeshData {
  std::vector<glm::dvec3> vertices;
  std::vector<std::int32_t> face_vertices;  // all faces' corners, in order
  std::vector<std::uint32_t> face_sizes;    // corners per face (>= 3)
};

/// One part named after the file; polygons with more than four corners are fan-split.
fe::FeModel mesh_to_model(const MeshData& mesh, FeFormat format, const std::string& name);

/// A vertex coordinate that is not finite: an error at `where`, or NaN under drop_nonfinite.
inline double mesh_nonfinite(ReadContext& ctx, const SourceLocation& where, std::size_t vertex, const char* axis, std::string_view value) {
  if (!ctx.params.drop_nonfinite)
    throw ParseError(where, "vertex " + std::to_string(vertex + 1) + ": " + axis + " is not a finite number, got \"" +
                                shorten_for_message(value) + "\" (--drop-nonfinite drops such vertices)");
  ctx.nonfinite = true;
  return std::nan("");
}

fe::FeModel read_off(std::string_view text, const std::string& name, ReadContext& ctx);
fe::FeModel read_obj(std::string_view text, const std::string& name, ReadContext& ctx);
fe::FeModel read_ply(std::string_view bytes, const std::string& name, ReadContext& ctx);
fe::FeModel read_stl(std::string_view bytes, const std::string& name, ReadContext& ctx);

}  // namespace tessera::io::fe_detail
