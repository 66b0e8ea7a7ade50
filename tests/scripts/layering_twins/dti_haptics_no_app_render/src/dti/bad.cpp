// Planted violation: tests/scripts/layering.cmake expects check_layering.cmake to refuse this.
#include "tessera/render/renderer.hpp"
int planted_violation();
