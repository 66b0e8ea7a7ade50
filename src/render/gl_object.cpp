#include "tessera/render/gl_object.hpp"

#include "tessera/render/gl.hpp"

namespace tessera::render::detail {

unsigned gl_create(GlKind kind) {
  GLuint name = 0;
  switch (kind) {
    case GlKind::buffer: glGenBuffers(1, &name); break;
    case GlKind::vertex_array: glGenVertexArrays(1, &name); break;
    case GlKind::texture: glGenTextures(1, &name); break;
    case GlKind::renderbuffer: glGenRenderbuffers(1, &name); break;
    case GlKind::framebuffer: glGenFramebuffers(1, &name); break;
    case GlKind::program: name = glCreateProgram(); break;
    case GlKind::shader: break;  // needs the stage: GlObject::adopt(glCreateShader(type))
  }
  return name;
}

void gl_destroy(GlKind kind, unsigned name) {
  switch (kind) {
    case GlKind::buffer: glDeleteBuffers(1, &name); break;
    case GlKind::vertex_array: glDeleteVertexArrays(1, &name); break;
    case GlKind::texture: glDeleteTextures(1, &name); break;
    case GlKind::renderbuffer: glDeleteRenderbuffers(1, &name); break;
    case GlKind::framebuffer: glDeleteFramebuffers(1, &name); break;
    case GlKind::program: glDeleteProgram(name); break;
    case GlKind::shader: glDeleteShader(name); break;
  }
}

}  // namespace tessera::render::detail
