#include "tessera/render/renderer.hpp"

#include <algorithm>

#include <glm/gtc/matrix_transform.hpp>

#include "tessera/render/gl.hpp"
#include "tessera/render/shader.hpp"

namespace tessera::render {
namespace {

glm::vec4 to_vec4(Rgba c) { return glm::vec4(red(c), green(c), blue(c), alpha(c)) / 255.0f; }

// The uniforms of shaders/common/camera.glsl. The model-view of a batch stored relative to
// `origin` folds the translation in double precision.
void set_camera(const Program& p, const FrameView& f, const glm::dvec3& origin) {
  p.set("u_model_view", glm::mat4(f.view * glm::translate(glm::dmat4(1.0), origin)));
  p.set("u_proj", glm::mat4(f.proj));
  p.set("u_orthographic", int(f.orthographic));
}

// Every ray-cast impostor pass (shaders/common/impostor.glsl) takes the same style.
void set_impostor(const Program& p, const FrameView& f, const glm::dvec3& origin, const SphereStyle& s) {
  set_camera(p, f, origin);
  p.set("u_radius_scale", s.radius_scale);
  p.set("u_material", glm::vec3(s.ambient, s.specular, s.shininess));
}

}  // namespace

Renderer::Renderer()
    : mesh_(std::make_unique<Program>("mesh/surface")),
      lines_(std::make_unique<Program>("mesh/lines")),
      spheres_(std::make_unique<Program>("mol/sphere")),
      cylinders_(std::make_unique<Program>("mol/cylinder")),
      tori_(std::make_unique<Program>("mol/torus")),
      spherical_triangles_(std::make_unique<Program>("mol/spherical_triangle")),
      tubelets_(std::make_unique<Program>("dti/tubelet")) {}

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
  f.background = glm::vec3(c);
  return f;
}

void Renderer::draw(const FrameView& f, const GpuMesh& mesh, const MeshStyle& s) const {
  mesh_->use();
  set_camera(*mesh_, f, mesh.origin());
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
  set_camera(*lines_, f, lines.origin());
  lines_->set("u_viewport", glm::vec2(f.size));
  lines_->set("u_background", f.background);
  lines_->set("u_min_contrast", lines.min_contrast());
  lines.draw();
}

void Renderer::draw(const FrameView& f, const GpuSpheres& spheres, const SphereStyle& s) const {
  spheres_->use();
  set_impostor(*spheres_, f, spheres.origin(), s);
  spheres.draw();
}

void Renderer::draw(const FrameView& f, const GpuCylinders& c, const SphereStyle& s) const {
  cylinders_->use();
  set_impostor(*cylinders_, f, c.origin(), s);
  c.draw();
}

void Renderer::draw(const FrameView& f, const GpuTori& t, const SphereStyle& s) const {
  tori_->use();
  set_impostor(*tori_, f, t.origin(), s);
  // The proxy is a box: only its front faces bound the patch on the eye's side (depth_greater),
  // and culling the back faces halves the fragments. The square fallback faces the eye.
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
  t.draw();
  glDisable(GL_CULL_FACE);
}

void Renderer::draw(const FrameView& f, const GpuSphericalTriangles& t, const SphereStyle& s) const {
  spherical_triangles_->use();
  set_impostor(*spherical_triangles_, f, t.origin(), s);
  spherical_triangles_->set("u_cutting_probes", 0);
  t.draw();
}

void Renderer::draw(const FrameView& f, const GpuTubelets& t, const TubeletStyle& s) const {
  tubelets_->use();
  set_camera(*tubelets_, f, t.origin());
  tubelets_->set("u_material", glm::vec3(s.ambient, s.specular, s.shininess));
  tubelets_->set("u_max_steps", s.max_steps);
  tubelets_->set("u_hit_tolerance", s.hit_tolerance);
  tubelets_->set("u_max_step_scale", std::max(s.max_step_scale, 1.0f));
  // As the tori: the box's front faces bound the tube on the eye's side, back faces are culled.
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
  t.draw();
  glDisable(GL_CULL_FACE);
}

}  // namespace tessera::render
