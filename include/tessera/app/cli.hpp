#pragma once
// Entry point of the tessera executable: the GUI when no subcommand is given, else a subcommand.
namespace tessera::cli {
int run(int argc, char** argv);
}
