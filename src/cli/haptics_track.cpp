// Stub: `tessera haptics track` belongs to the servo-loop owner, who replaces this file.
#include "commands.hpp"

namespace tessera::cli {

void register_haptics_track(CLI::App& haptics, CommandContext& ctx) {}

}  // namespace tessera::cli
