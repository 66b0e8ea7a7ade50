#include "tessera/app/cli.hpp"

int main(int argc, char** argv) { return tessera::cli::run(argc, argv); }
