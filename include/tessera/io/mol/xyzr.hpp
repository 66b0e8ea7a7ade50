#pragma once
// The xyzr format of MSMS and NanoShaper: one atom per line, "x y z radius" (Å), whitespace
// separated; blank lines and lines starting with # are skipped. docs/ses.md.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec4.hpp>

namespace tessera::io {

/// Throws ParseError("file:line:col: expected ...") on a malformed line (too few numbers, a
/// non-finite value, a negative radius), Error(io_error) when unreadable.
std::vector<glm::dvec4> read_xyzr(const std::filesystem::path& path);
std::vector<glm::dvec4> read_xyzr_text(std::string_view text, const std::string& name = "<memory>");

}  // namespace tessera::io
