// EGL headless context: surfaceless platform first (Mesa), then the device platform; GL 3.3 core,
// rendering goes to framebuffer objects so no EGL surface is needed.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <string>

#include "tessera/core/status.hpp"
#include "tessera/render/context.hpp"

namespace tessera::render::detail {
namespace {

class EglContext final : public GlContext {
 public:
  EglContext(EGLDisplay d, EGLContext c) : display_(d), context_(c) {}
  ~EglContext() override {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
    eglTerminate(display_);
  }
  Backend backend() const override { return Backend::egl; }
  void make_current() override { eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_); }
  void* proc_address(const char* name) override { return reinterpret_cast<void*>(eglGetProcAddress(name)); }

 private:
  EGLDisplay display_;
  EGLContext context_;
};

std::string egl_error() {
  char buf[32];
  std::snprintf(buf, sizeof buf, "EGL error 0x%04x", unsigned(eglGetError()));
  return buf;
}

EGLDisplay open_display(std::string& why) {
  auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!get_platform_display) { why = "eglGetPlatformDisplayEXT missing"; return EGL_NO_DISPLAY; }
  EGLint major = 0, minor = 0;
  EGLDisplay d = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (d != EGL_NO_DISPLAY && eglInitialize(d, &major, &minor)) return d;
  // Device platform: the first device that initialises (NVIDIA, or Mesa's software device).
  auto query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  if (query_devices) {
    EGLDeviceEXT devices[16];
    EGLint n = 0;
    if (query_devices(16, devices, &n))
      for (EGLint i = 0; i < n; ++i) {
        d = get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
        if (d != EGL_NO_DISPLAY && eglInitialize(d, &major, &minor)) return d;
      }
  }
  why = "no surfaceless or device display (" + egl_error() + ")";
  return EGL_NO_DISPLAY;
}

}  // namespace

std::unique_ptr<GlContext> create_egl_context() {
  std::string why;
  EGLDisplay display = open_display(why);
  if (display == EGL_NO_DISPLAY) throw Error(StatusCode::unsupported, "egl: " + why);
  if (!eglBindAPI(EGL_OPENGL_API)) {
    eglTerminate(display);
    throw Error(StatusCode::unsupported, "egl: desktop OpenGL API not available");
  }
  const EGLint config_attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT,
                                   EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint n = 0;
  if (!eglChooseConfig(display, config_attribs, &config, 1, &n) || n == 0) config = nullptr;  // EGL_KHR_no_config_context
  const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                    EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attribs);
  if (context == EGL_NO_CONTEXT) {
    std::string e = egl_error();
    eglTerminate(display);
    throw Error(StatusCode::unsupported, "egl: cannot create an OpenGL 3.3 core context (" + e + ")");
  }
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
    std::string e = egl_error();
    eglDestroyContext(display, context);
    eglTerminate(display);
    throw Error(StatusCode::unsupported, "egl: cannot make the context current without a surface (" + e + ")");
  }
  return std::make_unique<EglContext>(display, context);
}

}  // namespace tessera::render::detail
