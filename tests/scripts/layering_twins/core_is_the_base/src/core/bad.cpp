// Planted violation: tests/scripts/layering.cmake expects check_layering.cmake to refuse this.
#include "tessera/fe/model/model.hpp"
int planted_violation();
