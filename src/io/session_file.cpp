#include "tessera/io/session_file.hpp"

#include "tessera/core/status.hpp"
#include "tessera/io/atomic_file.hpp"

namespace tessera::io {

using nlohmann::json;

namespace {

SourceLocation location_of(const std::string& text, std::size_t byte, const std::filesystem::path& path) {
  SourceLocation loc{path.string(), 1, 1};
  for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') { ++loc.line; loc.column = 1; } else { ++loc.column; }
  }
  return loc;
}

}  // namespace

json read_session_file(const std::filesystem::path& path) {
  std::string text = read_file(path);
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    // nlohmann reports the byte after the offending token; map it to line:column.
    std::string what = e.what();
    auto pos = what.find("]: ");
    throw ParseError(location_of(text, e.byte > 0 ? e.byte - 1 : 0, path),
                     "session is not valid JSON: " + (pos == std::string::npos ? what : what.substr(pos + 3)));
  }
  if (!doc.is_object() || doc.value("format", "") != kSessionFormat)
    throw Error(StatusCode::invalid_input, path.string() + ": not a tessera session (expected \"format\": \"" + kSessionFormat + "\")");
  if (!doc.contains("version") || !doc["version"].is_number_integer())
    throw Error(StatusCode::invalid_input, path.string() + ": session has no integer \"version\"");
  int v = doc["version"].get<int>();
  if (v > kSessionVersion)
    throw Error(StatusCode::unsupported, path.string() + ": session version " + std::to_string(v) +
                                             " is newer than this tessera understands (" + std::to_string(kSessionVersion) + ")");
  return doc;
}

void write_session_file(const std::filesystem::path& path, json session) {
  session["format"] = kSessionFormat;
  session["version"] = kSessionVersion;
  write_file_atomic(path, session.dump(2) + "\n");
}

}  // namespace tessera::io
