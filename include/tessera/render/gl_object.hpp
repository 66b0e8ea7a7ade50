#pragma once
// One owning handle for every kind of GL object: made with its object, deleted with it, moved and
// never copied, so no class in render writes glGen*/glDelete* pairs of its own. Like the objects
// they own, handles are made and destroyed while the context is current. No GL header here, so
// the renderer's public headers, which app and cli include, stay free of GL declarations.
#include <utility>

namespace tessera::render {

enum class GlKind { buffer, vertex_array, texture, renderbuffer, framebuffer, program, shader };

namespace detail {
unsigned gl_create(GlKind kind);  // glGen*/glCreateProgram; shaders are created by type elsewhere
void gl_destroy(GlKind kind, unsigned name);
}  // namespace detail

template <GlKind K>
class GlObject {
 public:
  GlObject()
    requires(K != GlKind::shader)
      : name_(detail::gl_create(K)) {}
  /// Takes ownership of a name made elsewhere (glCreateShader, which needs the stage).
  static GlObject adopt(unsigned name) { return GlObject(name, 0); }
  ~GlObject() { reset(); }
  GlObject(GlObject&& other) noexcept : name_(std::exchange(other.name_, 0)) {}
  GlObject& operator=(GlObject&& other) noexcept {
    if (this != &other) {
      reset();
      name_ = std::exchange(other.name_, 0);
    }
    return *this;
  }
  GlObject(const GlObject&) = delete;
  GlObject& operator=(const GlObject&) = delete;

  unsigned id() const { return name_; }  // 0 once moved from
  /// Hands the name to the caller, who deletes it (the public compile_shader_file contract).
  unsigned release() { return std::exchange(name_, 0); }

 private:
  GlObject(unsigned name, int) : name_(name) {}
  void reset() {
    if (name_) detail::gl_destroy(K, std::exchange(name_, 0));
  }
  unsigned name_ = 0;
};

}  // namespace tessera::render
