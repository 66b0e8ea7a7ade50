#include "tessera/app/cartoon_representation.hpp"

namespace tessera::app {

const char* to_string(CartoonColorBy c) {
  switch (c) {
    case CartoonColorBy::secondary_structure: return "secondary_structure";
    case CartoonColorBy::rainbow: return "rainbow";
    case CartoonColorBy::chain: return "chain";
    case CartoonColorBy::residue_type: return "residue_type";
    case CartoonColorBy::b_factor: return "b_factor";
    case CartoonColorBy::per_atom: return "per_atom";
    case CartoonColorBy::uniform: return "uniform";
  }
  return "secondary_structure";
}

}  // namespace tessera::app
