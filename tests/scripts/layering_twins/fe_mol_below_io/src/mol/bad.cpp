// Planted violation: tests/scripts/layering.cmake expects check_layering.cmake to refuse this.
#include "tessera/io/input_file.hpp"
int planted_violation();
