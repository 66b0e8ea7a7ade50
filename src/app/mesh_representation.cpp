#include "tessera/app/mesh_representation.hpp"

namespace tessera::app {

const char* to_string(MeshColorBy c) {
  switch (c) {
    case MeshColorBy::uniform: return "uniform";
    case MeshColorBy::part: return "part";
    case MeshColorBy::metric: return "metric";
  }
  return "part";
}

}  // namespace tessera::app
