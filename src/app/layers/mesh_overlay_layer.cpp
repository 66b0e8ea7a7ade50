#include "tessera/app/layers/mesh_overlay_layer.hpp"

#include "tessera/app/mesh_document.hpp"

namespace tessera::app {

std::uint64_t MeshOverlayLayer::source_revision() const { return doc_.revision(); }

}  // namespace tessera::app
