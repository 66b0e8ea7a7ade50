// Planted violation: tests/scripts/layering.cmake expects check_layering.cmake to refuse this.
#include <imgui.h>
int planted_violation();
