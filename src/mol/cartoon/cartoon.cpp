#include "tessera/mol/cartoon/cartoon.hpp"

namespace tessera::mol {

// Stub of the contract: the geometry comes with the cartoon library.
CartoonResult build_cartoon(const Molecule&, std::span<const glm::vec3>, std::span<const SecondaryStructure>, const CartoonParams&,
                            Progress&) {
  CartoonResult r;
  r.status = Status::success();
  return r;
}

}  // namespace tessera::mol
