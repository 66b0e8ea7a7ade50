// libFuzzer target: the session reader (JSON, nesting and value checks, selections inside it). Any
// exception other than tessera::Error, a sanitizer report or a timeout is a bug.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "tessera/core/status.hpp"
#include "tessera/io/session_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto j = tessera::io::parse_session_text(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.json");
    (void)j.dump();
  } catch (const tessera::Error&) {
  }
  return 0;
}
