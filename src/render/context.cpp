#include "tessera/render/context.hpp"

#include <cstdlib>

#include "tessera/core/status.hpp"
#include "tessera/render/gl.hpp"

namespace tessera::render {

const char* to_string(Backend b) {
  switch (b) {
    case Backend::window: return "window";
    case Backend::egl: return "egl";
    case Backend::osmesa: return "osmesa";
  }
  return "?";
}

std::optional<Backend> parse_backend(std::string_view name) {
  if (name == "window") return Backend::window;
  if (name == "egl") return Backend::egl;
  if (name == "osmesa") return Backend::osmesa;
  return std::nullopt;
}

bool display_available() {
  auto set = [](const char* v) { const char* s = std::getenv(v); return s && *s; };
  return set("DISPLAY") || set("WAYLAND_DISPLAY");
}

std::unique_ptr<GlContext> create_context(const ContextOptions& options) {
  std::unique_ptr<GlContext> ctx;
  switch (options.backend) {
    case Backend::window: ctx = detail::create_window_context(options); break;
    case Backend::egl: ctx = detail::create_egl_context(); break;
    case Backend::osmesa: ctx = detail::create_osmesa_context(); break;
  }
  detail::load_gl(*ctx);
  return ctx;
}

std::unique_ptr<GlContext> create_headless_context(std::optional<Backend> requested) {
  if (requested) return create_context({.backend = *requested});
  std::string why;
  for (Backend b : {Backend::egl, Backend::osmesa}) {
    try {
      return create_context({.backend = b});
    } catch (const Error& e) {
      why += std::string(why.empty() ? "" : "; ") + e.what();
    }
  }
  throw Error(StatusCode::unsupported, "no headless OpenGL 3.3 context: " + why);
}

namespace detail {

void load_gl(GlContext& context) {
  auto loader = [](void* user, const char* name) -> GLADapiproc {
    return reinterpret_cast<GLADapiproc>(static_cast<GlContext*>(user)->proc_address(name));
  };
  int version = gladLoadGLUserPtr(loader, &context);
  if (version == 0 || GLAD_VERSION_MAJOR(version) * 10 + GLAD_VERSION_MINOR(version) < 33)
    throw Error(StatusCode::unsupported, std::string(to_string(context.backend())) + ": OpenGL 3.3 core is not available");
  auto str = [](GLenum e) { auto s = reinterpret_cast<const char*>(glGetString(e)); return std::string(s ? s : "?"); };
  context.set_description(std::string(to_string(context.backend())) + ": " + str(GL_RENDERER) + ", OpenGL " + str(GL_VERSION));
}

}  // namespace detail
}  // namespace tessera::render
