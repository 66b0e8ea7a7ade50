// The RAII handles under every GPU batch: a handle deletes its GL object when it dies, a move
// hands the object over (the source is left empty), and a moved batch still draws.
#include <gtest/gtest.h>

#include <vector>

#include "tessera/render/context.hpp"
#include "tessera/render/gl.hpp"
#include "tessera/render/renderer.hpp"
#include "tessera/render/shader.hpp"
#include "test_views.hpp"

using namespace tessera;
using namespace tessera::render;

class GlObjects : public ::testing::TestWithParam<Backend> {};

TEST_P(GlObjects, BufferIsDeletedWithItsHandleAndMovesOwnership) {
  auto ctx = create_headless_context(GetParam());
  const std::vector<float> data = {1, 2, 3, 4};
  unsigned id = 0;
  {
    Buffer a;
    a.assign(std::span<const float>(data));
    id = a.id();
    ASSERT_NE(id, 0u);
    EXPECT_TRUE(glIsBuffer(id));
    Buffer b = std::move(a);
    EXPECT_EQ(a.id(), 0u);
    EXPECT_EQ(b.id(), id);
    EXPECT_TRUE(glIsBuffer(id)) << "moving must not delete the object";
    Buffer c;
    c.assign(std::span<const float>(data));
    const unsigned replaced = c.id();
    c = std::move(b);
    EXPECT_FALSE(glIsBuffer(replaced)) << "move-assignment deletes the object it replaces";
    EXPECT_EQ(c.id(), id);
    GLint size = 0;
    c.bind();
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &size);
    EXPECT_EQ(size, GLint(data.size() * sizeof(float)));
  }
  EXPECT_FALSE(glIsBuffer(id));
}

TEST_P(GlObjects, VertexArrayTextureAndProgramAreDeletedWithTheirOwners) {
  auto ctx = create_headless_context(GetParam());
  unsigned vao = 0, tex = 0;
  {
    GpuMesh mesh;  // lays out its vertex array and texture buffer on construction
    const std::vector<glm::vec3> pos = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    const std::vector<std::uint32_t> tri = {0, 1, 2};
    mesh.upload({.positions = pos, .triangles = tri});
    tex = mesh.face_color_texture();
    EXPECT_TRUE(glIsTexture(tex));
    VertexArray v;
    Buffer b;
    v.attribute(b, {.location = 0, .components = 3});
    vao = v.id();
    EXPECT_TRUE(glIsVertexArray(vao));
  }
  EXPECT_FALSE(glIsTexture(tex));
  EXPECT_FALSE(glIsVertexArray(vao));
  unsigned program = 0;
  {
    GlObject<GlKind::program> p;
    program = p.id();
    EXPECT_TRUE(glIsProgram(program));
  }
  EXPECT_FALSE(glIsProgram(program));
  unsigned shader = compile_shader_file("mol/sphere.frag.glsl");  // the caller owns it
  EXPECT_TRUE(glIsShader(shader));
  glDeleteShader(shader);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

// The vertex array keeps naming the moved buffers: a sphere uploaded into one GpuSpheres and moved
// into another draws, and the moved-from one draws nothing.
TEST_P(GlObjects, MovedSpheresStillDraw) {
  auto ctx = create_headless_context(GetParam());
  glm::vec4 sphere(0, 0, 0, 1);
  Rgba white = pack_rgba(255, 255, 255);
  GpuSpheres a;
  a.upload({.center_radius = std::span(&sphere, 1), .colors = std::span(&white, 1)});
  GpuSpheres b = std::move(a);
  auto covered = [&](const GpuSpheres& s) {
    Image img = test::render_top_view(32, 32, [&](const Renderer& r, const FrameView& f) { r.draw(f, s, {}); });
    int n = 0;
    for (int y = 0; y < 32; ++y)
      for (int x = 0; x < 32; ++x) n += img.pixel(x, y)[0] > 0;
    return n;
  };
  EXPECT_GT(covered(b), 150);  // pi * 8^2 pixels
  EXPECT_EQ(b.count(), 1u);
  EXPECT_EQ(a.count(), 0u);
  EXPECT_EQ(covered(a), 0);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

INSTANTIATE_TEST_SUITE_P(Headless, GlObjects, ::testing::Values(Backend::egl, Backend::osmesa),
                         [](const auto& info) { return std::string(to_string(info.param)); });
