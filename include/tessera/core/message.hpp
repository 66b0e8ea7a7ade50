#pragma once
// Values quoted in error messages, shared by io and the algorithm modules (which cannot reach io).
#include <string>
#include <string_view>

namespace tessera {

/// A value quoted in an error message: at most `max_chars` characters (UTF-8 aware), with "..."
/// and the full length when cut, control bytes shown as '?'.
std::string shorten_for_message(std::string_view value, std::size_t max_chars = 40);

}  // namespace tessera
