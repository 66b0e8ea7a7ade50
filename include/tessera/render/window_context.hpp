#pragma once
// The GLFW window backend, for the app's main loop.
#include "tessera/render/context.hpp"

struct GLFWwindow;

namespace tessera::render {

class WindowContext : public GlContext {
 public:
  virtual GLFWwindow* window() const = 0;
  virtual void swap_buffers() = 0;
};

}  // namespace tessera::render
