#include "commands.hpp"

namespace tessera::cli {
void register_mol_structure(CLI::App&, CommandContext&) {}
}  // namespace tessera::cli
