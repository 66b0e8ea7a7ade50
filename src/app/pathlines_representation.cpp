#include "tessera/app/pathlines_representation.hpp"

namespace tessera::app {

const char* to_string(PathlineMode m) { return m == PathlineMode::clustered ? "clustered" : "direct"; }

}  // namespace tessera::app
