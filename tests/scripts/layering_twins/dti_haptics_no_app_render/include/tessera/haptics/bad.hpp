// Planted violation: tests/scripts/layering.cmake expects check_layering.cmake to refuse this.
#include "tessera/app/workbench.hpp"
int planted_violation();
