#include "commands.hpp"

namespace tessera::cli {
void register_fe_check(CLI::App&, CommandContext&) {}
}  // namespace tessera::cli
