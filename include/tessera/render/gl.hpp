#pragma once
// The one place GL declarations come from (glad, GL 3.3 core). Only render and app include it.
#include <glad/gl.h>
