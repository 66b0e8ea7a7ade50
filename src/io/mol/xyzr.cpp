#include "tessera/io/mol/xyzr.hpp"

#include <cmath>

#include "io/mol/structure_parsers.hpp"
#include "tessera/core/status.hpp"
#include "tessera/io/input_file.hpp"

namespace tessera::io {

std::vector<glm::dvec4> read_xyzr_text(std::string_view text, const std::string& name) {
  check_line_length(text, name);
  std::vector<glm::dvec4> atoms;
  static const char* what[4] = {"x", "y", "z", "the radius"};
  int line_no = 0;
  while (!text.empty()) {
    const std::size_t eol = text.find('\n');
    std::string_view line = text.substr(0, eol);
    text.remove_prefix(eol == std::string_view::npos ? text.size() : eol + 1);
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    std::size_t pos = line.find_first_not_of(" \t");
    if (pos == std::string_view::npos || line[pos] == '#') continue;
    glm::dvec4 a(0.0);
    for (int k = 0; k < 4; ++k) {
      pos = line.find_first_not_of(" \t", pos);
      if (pos == std::string_view::npos)
        throw ParseError({name, line_no, int(line.size()) + 1}, std::string("expected 4 numbers (x y z radius), missing ") + what[k]);
      const std::size_t end = std::min(line.find_first_of(" \t", pos), line.size());
      a[k] = detail::parse_real(line.substr(pos, end - pos), name, line_no, int(pos) + 1, what[k]);
      if (!std::isfinite(a[k])) throw ParseError({name, line_no, int(pos) + 1}, std::string(what[k]) + " is not finite");
      if (k == 3 && a[k] < 0) throw ParseError({name, line_no, int(pos) + 1}, "expected a radius >= 0");
      pos = end;
    }
    // MSMS allows trailing fields (atom names); they are ignored.
    atoms.push_back(a);
  }
  return atoms;
}

std::vector<glm::dvec4> read_xyzr(const std::filesystem::path& path) {
  return read_xyzr_text(read_input_file(path), path.string());
}

}  // namespace tessera::io
