#include <cstdio>

#include "tessera/app/cli.hpp"

namespace tessera::cli {
int run(int, char**) {
  std::puts("tessera " TESSERA_VERSION);
  return 0;
}
}  // namespace tessera::cli
