#pragma once
// Session files on disk: JSON with a format tag and version. Unknown keys survive a load/save
// cycle because the app writes its known keys over the document it loaded.
#include <filesystem>
#include <nlohmann/json.hpp>

namespace tessera::io {

inline constexpr const char* kSessionFormat = "tessera-session";
inline constexpr int kSessionVersion = 1;

/// Reads and checks a session: throws ParseError ("file:line:col: ...") for broken JSON,
/// Error(invalid_input) for a wrong format tag, and Error(unsupported) for a newer version.
nlohmann::json read_session_file(const std::filesystem::path& path);
/// Stamps format + version and writes atomically (pretty-printed, stable key order).
void write_session_file(const std::filesystem::path& path, nlohmann::json session);

}  // namespace tessera::io
