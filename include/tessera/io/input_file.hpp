#pragma once
// The one input policy of every reader (docs/reliability.md): only regular files are read, sizes
// are known before anything is allocated, nesting and expansion are bounded, values echoed in
// errors are shortened, and no library exception text reaches the user.
#include <cstdint>
#include <exception>
#include <filesystem>
#include <string>
#include <string_view>

#include "tessera/core/message.hpp"

namespace tessera::io {

/// Largest text file read whole into memory (decks, meshes, structures), bytes.
inline constexpr std::uint64_t max_text_input_bytes = std::uint64_t(4) << 30;
/// Largest session or quality-profile JSON file, bytes.
inline constexpr std::uint64_t max_json_input_bytes = std::uint64_t(64) << 20;
/// Deepest nesting of JSON arrays and objects accepted (sessions need 6).
inline constexpr std::size_t max_json_depth = 256;
/// Longest line of a text deck or mesh, bytes (Nastran cards are 80 columns; free-field lines a
/// few hundred). A longer line is damage or binary data, not a deck.
inline constexpr std::size_t max_line_bytes = std::size_t(1) << 20;
/// INCLUDE expansion: statements expanded in one deck, and bytes of the expanded text.
inline constexpr std::size_t max_include_count = 10000;
inline constexpr std::uint64_t max_include_bytes = max_text_input_bytes;

/// Checks that `path` names an existing, readable regular file (links are followed) and returns
/// its size in bytes. Throws Error(io_error) "PATH: is a directory" / "is a FIFO (named pipe)" /
/// "is a device" / "is a socket" / "no such file" / "permission denied"; never opens a FIFO or
/// device, so it cannot block.
std::uint64_t check_input_file(const std::filesystem::path& path);

/// Reads a regular file whole after check_input_file; refuses files over `max_bytes` with an error
/// naming the size and the limit. Throws Error(io_error).
std::string read_input_file(const std::filesystem::path& path, std::uint64_t max_bytes = max_text_input_bytes);

using ::tessera::shorten_for_message;  // core/message.hpp

/// What a text holds, from one pass: used to say why nothing was found in a file.
struct TextShape {
  std::uint64_t bytes = 0;
  std::uint64_t lf_count = 0, cr_count = 0, nul_count = 0;
  std::uint64_t binary_count = 0;     // bytes < 0x20 other than \t \n \r \f, and 0x7f
  std::uint64_t longest_line = 0;     // bytes, without the line end
  std::uint64_t longest_line_at = 0;  // byte offset where it starts
  int longest_line_number = 0;        // 1-based (lines end at \n)
};
TextShape text_shape(std::string_view text);
/// "the file is empty", "the file holds only NUL bytes", "the file uses CR-only line endings
/// (classic Mac OS); convert them to LF", "the file is binary data", or "" when nothing stands out.
std::string describe_text_shape(const TextShape& shape);

/// Throws ParseError("name:LINE:1: line of N bytes is over the limit of M bytes ...") when a line
/// of `text` is longer than `limit`.
void check_line_length(std::string_view text, const std::string& name, std::size_t limit = max_line_bytes);

/// Throws ParseError("name:line:col: JSON nested deeper than N levels") before a parser recurses
/// on it; strings are skipped correctly.
void check_json_depth(std::string_view text, const std::string& name, std::size_t limit = max_json_depth);

/// The message a user sees for an exception thrown while working on `subject` (a file name or a
/// command): tessera errors as they are; std::bad_alloc, std::length_error, std::out_of_range and
/// other library exceptions as a sentence naming `subject`, never their library text.
std::string user_message(const std::exception& e, std::string_view subject);
/// Same for the exception in flight (call inside a catch block); works for non-std exceptions too.
std::string user_message(std::exception_ptr e, std::string_view subject);

}  // namespace tessera::io
