#include "commands.hpp"

namespace tessera::cli {
void register_fe_convert(CLI::App&, CommandContext&) {}
}  // namespace tessera::cli
