// OSMesa fallback context (Mesa < 25.1). OSMesa needs a client buffer to make the context current;
// tessera draws into framebuffer objects, so a tiny one suffices.
#include <GL/osmesa.h>

#include <vector>

#include "tessera/core/status.hpp"
#include "tessera/render/context.hpp"

namespace tessera::render::detail {
namespace {

class OsMesaContext final : public GlContext {
 public:
  explicit OsMesaContext(OSMesaContext c) : context_(c), buffer_(16 * 16 * 4) {}
  ~OsMesaContext() override { OSMesaDestroyContext(context_); }
  Backend backend() const override { return Backend::osmesa; }
  void make_current() override {
    if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, 16, 16))
      throw Error(StatusCode::unsupported, "osmesa: cannot make the context current");
  }
  void* proc_address(const char* name) override { return reinterpret_cast<void*>(OSMesaGetProcAddress(name)); }

 private:
  OSMesaContext context_;
  std::vector<unsigned char> buffer_;
};

}  // namespace

std::unique_ptr<GlContext> create_osmesa_context() {
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  OSMesaContext c = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!c) throw Error(StatusCode::unsupported, "osmesa: cannot create an OpenGL 3.3 core context");
  auto ctx = std::make_unique<OsMesaContext>(c);
  ctx->make_current();
  return ctx;
}

}  // namespace tessera::render::detail
