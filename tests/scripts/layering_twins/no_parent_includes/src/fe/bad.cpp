// Planted violation: tests/scripts/layering.cmake expects check_layering.cmake to refuse this.
#include "../mol/structure/molecule.hpp"
int planted_violation();
