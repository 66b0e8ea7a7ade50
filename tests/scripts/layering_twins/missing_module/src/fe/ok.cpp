// A clean file: this twin fails only because REQUIRE names a module it lacks.
#include "tessera/core/status.hpp"
