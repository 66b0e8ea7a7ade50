#pragma once
// The one input policy of every reader (docs/reliability.md): only regular files are read, sizes
// are known before anything is allocated, and values echoed in errors are shortened.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace tessera::io {

/// Largest text file read whole into memory (decks, meshes, structures, sessions), bytes.
inline constexpr std::uint64_t max_text_input_bytes = std::uint64_t(4) << 30;

/// Checks that `path` names an existing, readable regular file (links are followed) and returns
/// its size in bytes. Throws Error(io_error) "PATH: is a directory" / "is a FIFO (named pipe)" /
/// "is a device" / "is a socket" / "no such file" / "permission denied"; never opens a FIFO or
/// device, so it cannot block.
std::uint64_t check_input_file(const std::filesystem::path& path);

/// Reads a regular file whole after check_input_file; refuses files over `max_bytes` with an error
/// naming the size and the limit. Throws Error(io_error).
std::string read_input_file(const std::filesystem::path& path, std::uint64_t max_bytes = max_text_input_bytes);

/// A value quoted in an error message: at most `max_chars` characters (UTF-8 aware), with "..."
/// and the full length when cut, control bytes shown as '?'.
std::string shorten_for_message(std::string_view value, std::size_t max_chars = 40);

}  // namespace tessera::io
