#include "tessera/render/gl_object.hpp"

#include "tessera/render/gl.hpp"

namespace tessera::render::detail {
namespace {

// Every glGen* shares one signature and every glDelete* another, so one pair per kind suffices.
struct NameFunctions {
  PFNGLGENBUFFERSPROC gen = nullptr;
  PFNGLDELETEBUFFERSPROC del = nullptr;
};

NameFunctions name_functions(GlKind kind) {
  switch (kind) {
    case GlKind::buffer: return {glGenBuffers, glDeleteBuffers};
    case GlKind::vertex_array: return {glGenVertexArrays, glDeleteVertexArrays};
    case GlKind::texture: return {glGenTextures, glDeleteTextures};
    case GlKind::renderbuffer: return {glGenRenderbuffers, glDeleteRenderbuffers};
    case GlKind::framebuffer: return {glGenFramebuffers, glDeleteFramebuffers};
    case GlKind::program: case GlKind::shader: break;  // created and deleted one by one
  }
  return {};
}

}  // namespace

unsigned gl_create(GlKind kind) {
  if (kind == GlKind::program) return glCreateProgram();
  GLuint name = 0;
  if (auto f = name_functions(kind); f.gen) f.gen(1, &name);  // shaders: GlObject::adopt
  return name;
}

void gl_destroy(GlKind kind, unsigned name) {
  if (kind == GlKind::program) return glDeleteProgram(name);
  if (kind == GlKind::shader) return glDeleteShader(name);
  name_functions(kind).del(1, &name);
}

}  // namespace tessera::render::detail
