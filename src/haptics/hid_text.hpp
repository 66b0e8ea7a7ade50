#pragma once
// hidapi's wide strings (product, manufacturer, serial) as plain text: ASCII kept, the rest '?'
// (a device name is shown and compared, never parsed). Private to the hidapi files.
#include <string>

namespace tessera::haptics {

inline std::string narrow(const wchar_t* w) {
  std::string s;
  if (w)
    for (; *w; ++w) s += *w < 128 ? char(*w) : '?';
  return s;
}

}  // namespace tessera::haptics
