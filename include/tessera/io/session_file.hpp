#pragma once
// Session files on disk: JSON with a format tag and version. Unknown keys survive a load/save
// cycle because the app writes its known keys over the document it loaded.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string_view>

namespace tessera::io {

inline constexpr const char* kSessionFormat = "tessera-session";
inline constexpr int kSessionVersion = 1;

/// Reads and checks a session through the input policy (regular file, at most
/// max_json_input_bytes, nesting at most max_json_depth): throws ParseError ("file:line:col: ...")
/// for broken or too deeply nested JSON, Error(invalid_input) for a wrong format tag or a value
/// out of range (naming the file and the key, see check_session_values), Error(unsupported) for
/// a newer version, Error(io_error) when the file cannot be read.
nlohmann::json read_session_file(const std::filesystem::path& path);
/// Same for session text already in memory (`name` in messages).
nlohmann::json parse_session_text(std::string_view text, const std::string& name);
/// Checks the values tessera uses (viewport, camera, background, document settings, selections)
/// against their ranges; throws Error(invalid_input) "name: camera.fov_y_deg: expected a number
/// in [1, 179], got 0".
void check_session_values(const nlohmann::json& session, const std::string& name);
/// Stamps format + version and writes atomically (pretty-printed, stable key order).
void write_session_file(const std::filesystem::path& path, nlohmann::json session);

}  // namespace tessera::io
