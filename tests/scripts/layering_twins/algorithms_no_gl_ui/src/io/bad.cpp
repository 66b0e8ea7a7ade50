// Planted violation: tests/scripts/layering.cmake expects check_layering.cmake to refuse this.
#include <GLFW/glfw3.h>
int planted_violation();
