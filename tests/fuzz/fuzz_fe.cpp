// libFuzzer target for one FE deck parser (FUZZ_FORMAT): parse, and when that succeeds write the
// model back and parse the result again. Any exception other than tessera::Error, any sanitizer
// report or a timeout is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "tessera/io/fe/fe_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tessera;
  const auto format = static_cast<io::FeFormat>(FUZZ_FORMAT);
  try {
    // A name in a folder that does not exist, so INCLUDE statements cannot reach real files.
    const fe::FeModel m = io::parse_fe_model(std::string(reinterpret_cast<const char*>(data), size), format, "/nonexistent-fuzz/input");
    const std::string out = io::format_fe_model(m, format);
    const fe::FeModel again = io::parse_fe_model(out, format, "/nonexistent-fuzz/again");
    if (again.shell_count() != m.shell_count() || again.node_count() != m.node_count()) __builtin_trap();
  } catch (const Error&) {
  }
  return 0;
}
