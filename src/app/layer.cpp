#include "tessera/app/layer.hpp"

#include <algorithm>

namespace tessera::app {

using nlohmann::json;

void LineData::add(const glm::vec3& a, const glm::vec3& b, Rgba color, float width_px) {
  positions.push_back(a);
  positions.push_back(b);
  colors.push_back(color);
  widths_px.push_back(width_px);
}

// The GPU copies of one layer's batches, in the same order.
struct Layer::Gpu {
  std::vector<std::unique_ptr<render::GpuMesh>> meshes;
  std::vector<std::unique_ptr<render::GpuLines>> lines;
  std::vector<std::unique_ptr<render::GpuSpheres>> spheres;
  std::vector<std::unique_ptr<render::GpuCylinders>> cylinders;
  std::vector<std::unique_ptr<render::GpuTori>> tori;
  std::vector<std::unique_ptr<render::GpuSphericalTriangles>> triangles;
  std::vector<std::unique_ptr<render::GpuTubelets>> tubelets;

  void upload(const LayerBatches& b) {
    *this = {};
    for (const auto& m : b.meshes) {
      meshes.push_back(std::make_unique<render::GpuMesh>());
      meshes.back()->upload({.origin = m.origin, .positions = m.positions, .normals = m.normals, .triangles = m.triangles,
                             .vertex_colors = m.vertex_colors, .triangle_colors = m.triangle_colors});
    }
    for (const auto& l : b.lines) {
      lines.push_back(std::make_unique<render::GpuLines>());
      lines.back()->upload({.origin = l.origin, .positions = l.positions, .colors = l.colors, .widths_px = l.widths_px, .min_contrast = l.min_contrast});
    }
    for (const auto& s : b.spheres) {
      spheres.push_back(std::make_unique<render::GpuSpheres>());
      spheres.back()->upload({.origin = s.origin, .center_radius = s.center_radius, .colors = s.colors});
    }
    for (const auto& c : b.cylinders) {
      cylinders.push_back(std::make_unique<render::GpuCylinders>());
      cylinders.back()->upload({.origin = c.origin, .start_radius = c.start_radius, .end = c.end, .colors = c.colors});
    }
    for (const auto& t : b.tori) {
      tori.push_back(std::make_unique<render::GpuTori>());
      tori.back()->upload({.origin = t.origin, .center_major = t.center_major, .axis_minor = t.axis_minor, .visibility = t.visibility,
                           .wedge_start = t.wedge_start, .wedge_end = t.wedge_end, .full_revolution = t.full_revolution, .colors = t.colors});
    }
    for (const auto& t : b.triangles) {
      triangles.push_back(std::make_unique<render::GpuSphericalTriangles>());
      triangles.back()->upload({.origin = t.origin, .probe = t.probe, .vertices = t.vertices, .colors = t.colors,
                                .cutting_range = t.cutting_range, .cutting_probes = t.cutting_probes});
    }
    for (const auto& t : b.tubelets) {
      tubelets.push_back(std::make_unique<render::GpuTubelets>());
      tubelets.back()->upload({.origin = t.origin, .center_length = t.center_length, .orientation = t.orientation, .radii = t.radii,
                               .plane_left = t.plane_left, .plane_right = t.plane_right, .rho_right = t.rho_right, .colors = t.colors});
    }
  }

  void draw(const render::Renderer& r, const render::FrameView& f, const LayerBatches& b) const {
    for (std::size_t i = 0; i < meshes.size(); ++i)
      if (meshes[i]->triangle_count()) r.draw(f, *meshes[i], b.meshes[i].style);
    for (const auto& l : lines)
      if (l->segment_count()) r.draw(f, *l);
    for (std::size_t i = 0; i < spheres.size(); ++i)
      if (spheres[i]->count()) r.draw(f, *spheres[i], b.spheres[i].style);
    for (std::size_t i = 0; i < cylinders.size(); ++i)
      if (cylinders[i]->count()) r.draw(f, *cylinders[i], b.cylinders[i].style);
    for (std::size_t i = 0; i < tori.size(); ++i)
      if (tori[i]->count()) r.draw(f, *tori[i], b.tori[i].style);
    for (std::size_t i = 0; i < triangles.size(); ++i)
      if (triangles[i]->count()) r.draw(f, *triangles[i], b.triangles[i].style);
    for (std::size_t i = 0; i < tubelets.size(); ++i)
      if (tubelets[i]->count()) r.draw(f, *tubelets[i], b.tubelets[i].style);
  }
};

Layer::Layer(std::string type) : type_(std::move(type)) {}
Layer::~Layer() = default;

void Layer::set_visible(bool v) {
  if (v == visible_) return;
  visible_ = v;
  if (stack_) stack_->touch();
}

void Layer::touch() {
  ++settings_revision_;
  if (stack_) stack_->touch();
}

json Layer::save() const {
  json j = extra_;
  j.update(settings());
  return j;
}

void Layer::load(const json& entry) {
  apply_settings(entry);
  extra_ = entry.is_object() ? entry : json::object();
  touch();
}

const LayerBatches& Layer::batches() {
  const std::uint64_t source = source_revision();
  if (source != built_source_ || settings_revision_ != built_settings_) {
    batches_.clear();
    build(batches_);
    built_source_ = source;
    built_settings_ = settings_revision_;
    uploaded_ = false;
  }
  return batches_;
}

void Layer::draw(const render::Renderer& renderer, const render::FrameView& frame) {
  if (!visible_) return;
  const LayerBatches& b = batches();
  if (!gpu_) gpu_ = std::make_unique<Gpu>();
  if (!uploaded_) {
    gpu_->upload(b);
    uploaded_ = true;
  }
  gpu_->draw(renderer, frame, b);
}

void Layer::release_gpu() {
  gpu_.reset();
  uploaded_ = false;
}

// [SECTION] stack

Layer& LayerStack::add(std::unique_ptr<Layer> layer) {
  layer->stack_ = this;
  layers_.push_back(std::move(layer));
  touch();
  return *layers_.back();
}

void LayerStack::remove(std::size_t index) {
  if (index >= layers_.size()) return;
  layers_.erase(layers_.begin() + std::ptrdiff_t(index));
  touch();
}

void LayerStack::move(std::size_t from, std::size_t to) {
  if (layers_.empty()) return;
  from = std::min(from, layers_.size() - 1);
  to = std::min(to, layers_.size() - 1);
  if (from == to) return;
  auto l = std::move(layers_[from]);
  layers_.erase(layers_.begin() + std::ptrdiff_t(from));
  layers_.insert(layers_.begin() + std::ptrdiff_t(to), std::move(l));
  touch();
}

void LayerStack::clear() {
  layers_.clear();
  touch();
}

Layer* LayerStack::find(const std::string& type) {
  for (auto& l : layers_)
    if (l->type() == type) return l.get();
  return nullptr;
}

const Layer* LayerStack::find(const std::string& type) const { return const_cast<LayerStack*>(this)->find(type); }

void LayerStack::draw(const render::Renderer& renderer, const render::FrameView& frame) {
  for (auto& l : layers_) l->draw(renderer, frame);
}

void LayerStack::release_gpu() {
  for (auto& l : layers_) l->release_gpu();
}

}  // namespace tessera::app
