#include "tessera/app/mesh_representation.hpp"

namespace tessera::app {

const char* to_string(MeshColorBy c) { return c == MeshColorBy::uniform ? "uniform" : "part"; }

}  // namespace tessera::app
