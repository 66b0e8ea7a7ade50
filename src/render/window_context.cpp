// GLFW window backend: OpenGL 3.3 core, forward compatible, vsync on.
#include <GLFW/glfw3.h>

#include <string>

#include "tessera/core/status.hpp"
#include "tessera/render/window_context.hpp"

namespace tessera::render::detail {
namespace {

std::string glfw_error() {
  const char* msg = nullptr;
  glfwGetError(&msg);
  return msg ? msg : "unknown GLFW error";
}

class GlfwContext final : public WindowContext {
 public:
  explicit GlfwContext(GLFWwindow* w) : window_(w) {}
  ~GlfwContext() override {
    glfwDestroyWindow(window_);
    glfwTerminate();
  }
  Backend backend() const override { return Backend::window; }
  void make_current() override { glfwMakeContextCurrent(window_); }
  void* proc_address(const char* name) override { return reinterpret_cast<void*>(glfwGetProcAddress(name)); }
  GLFWwindow* window() const override { return window_; }
  void swap_buffers() override { glfwSwapBuffers(window_); }

 private:
  GLFWwindow* window_;
};

}  // namespace

std::unique_ptr<GlContext> create_window_context(const ContextOptions& o) {
  if (!glfwInit()) throw Error(StatusCode::unsupported, "window: cannot open a display (" + glfw_error() + ")");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_VISIBLE, o.visible ? GLFW_TRUE : GLFW_FALSE);
  GLFWwindow* w = glfwCreateWindow(o.width, o.height, o.title.c_str(), nullptr, nullptr);
  if (!w) {
    std::string e = glfw_error();
    glfwTerminate();
    throw Error(StatusCode::unsupported, "window: cannot create an OpenGL 3.3 core window (" + e + ")");
  }
  glfwMakeContextCurrent(w);
  glfwSwapInterval(1);
  return std::make_unique<GlfwContext>(w);
}

}  // namespace tessera::render::detail
