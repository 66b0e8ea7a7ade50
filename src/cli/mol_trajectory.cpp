#include "commands.hpp"

namespace tessera::cli {
void register_mol_trajectory(CLI::App&, CommandContext&) {}
}  // namespace tessera::cli
