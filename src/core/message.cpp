#include "tessera/core/message.hpp"

namespace tessera {

std::string shorten_for_message(std::string_view value, std::size_t max_chars) {
  std::string out;
  std::size_t chars = 0, i = 0;
  for (; i < value.size() && chars < max_chars; ++chars) {
    const unsigned char c = static_cast<unsigned char>(value[i]);
    std::size_t len = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 1;
    if (i + len > value.size()) len = 1;
    if (len == 1) out += (c < 0x20 || c == 0x7f || c >= 0x80) ? '?' : char(c);
    else out.append(value.substr(i, len));
    i += len;
  }
  if (i < value.size()) out += "... (" + std::to_string(value.size()) + " bytes)";
  return out;
}

}  // namespace tessera
