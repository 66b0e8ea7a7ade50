#pragma once
// OpenGL context backends chosen by name: "window" (GLFW), "egl" (EGL surfaceless/device, the
// headless default) and "osmesa" (fallback). Each hands the GL loader its own GetProcAddress.
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace tessera::render {

enum class Backend { window, egl, osmesa };

const char* to_string(Backend b);
std::optional<Backend> parse_backend(std::string_view name);

class GlContext {
 public:
  virtual ~GlContext() = default;
  virtual Backend backend() const = 0;
  virtual void make_current() = 0;
  virtual void* proc_address(const char* name) = 0;
  /// "egl: llvmpipe (LLVM 15.0.6, 256 bits), OpenGL 4.5 core, Mesa 22.3.6" after load.
  std::string description() const { return description_; }
  void set_description(std::string d) { description_ = std::move(d); }

 private:
  std::string description_;
};

struct ContextOptions {
  Backend backend = Backend::egl;
  int width = 1280, height = 800;  // window size (headless contexts render to framebuffers)
  std::string title = "tessera";
  bool visible = true;
};

/// Creates the context, makes it current and loads GL 3.3 core through it.
/// Throws tessera::Error(unsupported) with a one-line reason when the backend cannot start.
std::unique_ptr<GlContext> create_context(const ContextOptions& options);

/// Headless context: the requested backend, else egl, else osmesa; the error lists every attempt.
std::unique_ptr<GlContext> create_headless_context(std::optional<Backend> requested = std::nullopt);

/// Whether a display is available for the window backend ($DISPLAY or $WAYLAND_DISPLAY).
bool display_available();

namespace detail {
std::unique_ptr<GlContext> create_egl_context();
std::unique_ptr<GlContext> create_osmesa_context();
std::unique_ptr<GlContext> create_window_context(const ContextOptions& options);
void load_gl(GlContext& context);  // glad through the context's GetProcAddress; fills description
}  // namespace detail

}  // namespace tessera::render
