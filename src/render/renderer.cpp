#include "tessera/render/renderer.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include "tessera/render/gl.hpp"
#include "tessera/render/shader.hpp"

namespace tessera::render {
namespace {

glm::vec4 to_vec4(Rgba c) { return glm::vec4(red(c), green(c), blue(c), alpha(c)) / 255.0f; }

// Model-view for a batch stored relative to `origin`: the translation is folded in double precision.
glm::mat4 model_view(const FrameView& f, const glm::dvec3& origin) {
  return glm::mat4(f.view * glm::translate(glm::dmat4(1.0), origin));
}

}  // namespace

Renderer::Renderer()
    : mesh_(std::make_unique<Program>("mesh/surface")),
      lines_(std::make_unique<Program>("mesh/lines")),
      spheres_(std::make_unique<Program>("mol/sphere")),
      cylinders_(std::make_unique<Program>("mol/cylinder")) {}

Renderer::~Renderer() = default;

FrameView Renderer::begin(const Framebuffer& target, const Camera& camera, Rgba bg) const {
  target.bind();
  glm::vec4 c = to_vec4(bg);
  glClearColor(c.x, c.y, c.z, c.w);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDisable(GL_CULL_FACE);  // FE shells are seen from both sides
  glDisable(GL_BLEND);
  FrameView f;
  f.size = {target.width(), target.height()};
  f.view = camera.view();
  f.proj = camera.proj(double(f.size.x) / double(f.size.y));
  f.orthographic = camera.projection == Projection::orthographic;
  return f;
}

void Renderer::draw(const FrameView& f, const GpuMesh& mesh, const MeshStyle& s) const {
  mesh_->use();
  mesh_->set("u_model_view", model_view(f, mesh.origin()));
  mesh_->set("u_proj", glm::mat4(f.proj));
  mesh_->set("u_smooth", int(s.smooth && mesh.has_normals()));
  mesh_->set("u_color_source", int(s.color_source));
  mesh_->set("u_color", to_vec4(s.color));
  mesh_->set("u_face_colors", 0);
  mesh_->set("u_material", glm::vec3(s.ambient, s.specular, s.shininess));
  if (s.offset_for_lines) {
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 1.0f);
  }
  mesh.draw();
  glDisable(GL_POLYGON_OFFSET_FILL);
}

void Renderer::draw(const FrameView& f, const GpuLines& lines) const {
  lines_->use();
  lines_->set("u_model_view", model_view(f, lines.origin()));
  lines_->set("u_proj", glm::mat4(f.proj));
  lines_->set("u_viewport", glm::vec2(f.size));
  lines.draw();
}

void Renderer::draw(const FrameView& f, const GpuSpheres& spheres, const SphereStyle& s) const {
  spheres_->use();
  spheres_->set("u_model_view", model_view(f, spheres.origin()));
  spheres_->set("u_proj", glm::mat4(f.proj));
  spheres_->set("u_orthographic", int(f.orthographic));
  spheres_->set("u_radius_scale", s.radius_scale);
  spheres_->set("u_material", glm::vec3(s.ambient, s.specular, s.shininess));
  spheres.draw();
}

void Renderer::draw(const FrameView& f, const GpuCylinders& c, const SphereStyle& s) const {
  cylinders_->use();
  cylinders_->set("u_model_view", model_view(f, c.origin()));
  cylinders_->set("u_proj", glm::mat4(f.proj));
  cylinders_->set("u_orthographic", int(f.orthographic));
  cylinders_->set("u_radius_scale", s.radius_scale);
  cylinders_->set("u_material", glm::vec3(s.ambient, s.specular, s.shininess));
  c.draw();
}

}  // namespace tessera::render
