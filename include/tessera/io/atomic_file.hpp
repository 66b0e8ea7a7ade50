#pragma once
// Writing never destroys the original: write a temporary file beside the target, then rename.
#include <filesystem>
#include <functional>
#include <ostream>
#include <string_view>

namespace tessera::io {

/// Calls `write` with a stream to a temporary file in the target's directory, flushes it and
/// renames it over `path`. On any failure the temporary is removed, the original is untouched and
/// tessera::Error(io_error) is thrown.
void write_file_atomic(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write);
void write_file_atomic(const std::filesystem::path& path, std::string_view contents);

/// Reads a whole file; throws tessera::Error(io_error) naming the file when it cannot.
std::string read_file(const std::filesystem::path& path);

}  // namespace tessera::io
