#pragma once
// A document is its model plus an ordered list of layers (Polyscope's structures and quantities).
// A layer turns the model into plain render batches when the document's revision or its own
// settings move, draws them, and owns and saves its settings. The batches are kept on the CPU
// too, so tests (and picking of what is drawn) see exactly what goes to the GPU.
// docs/architecture.md "How to add a layer" walks through a new one.
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tessera/render/batches.hpp"
#include "tessera/render/renderer.hpp"

namespace tessera::app {

// [SECTION] batches: owned copies of render/batches.hpp

struct MeshData {
  glm::dvec3 origin{0.0};
  std::vector<glm::vec3> positions, normals;   // per vertex, relative to origin
  std::vector<std::uint32_t> triangles;        // 3 per triangle
  std::vector<Rgba> triangle_colors;           // per triangle
  std::vector<Rgba> vertex_colors;             // per vertex (style.color_source = vertex), or empty
  render::MeshStyle style;
};

struct LineData {
  glm::dvec3 origin{0.0};
  std::vector<glm::vec3> positions;            // 2 per segment, relative to origin
  std::vector<Rgba> colors;                    // 1 per segment
  std::vector<float> widths_px;                // 1 per segment
  float min_contrast = 1.0f;                   // render::LineBatch::min_contrast
  void add(const glm::vec3& a, const glm::vec3& b, Rgba color, float width_px);
  std::size_t segment_count() const { return colors.size(); }
};

struct SphereData {
  glm::dvec3 origin{0.0};
  std::vector<glm::vec4> center_radius;        // xyz relative to origin, w = radius (world units)
  std::vector<Rgba> colors;                    // 1 per sphere
  render::SphereStyle style;
};

struct CylinderData {
  glm::dvec3 origin{0.0};
  std::vector<glm::vec4> start_radius;         // xyz relative to origin, w = radius
  std::vector<glm::vec3> end;
  std::vector<Rgba> colors;                    // 2 per cylinder
  render::SphereStyle style;
};

/// Torus patches of a solvent excluded surface (render::TorusBatch).
struct TorusData {
  glm::dvec3 origin{0.0};
  std::vector<glm::vec4> center_major;         // xyz centre relative to origin, w = major radius R
  std::vector<glm::vec4> axis_minor;           // xyz unit axis (atom 0 to atom 1), w = minor radius r
  std::vector<glm::vec4> visibility;           // xyz centre relative to origin, w = radius (eq. 3.4)
  std::vector<glm::vec3> wedge_start;          // unit, centre towards the first end probe (perpendicular to the axis)
  std::vector<glm::vec3> wedge_end;            // the same towards the second; right-handed about the axis
  std::vector<std::uint8_t> full_revolution;   // 1 per torus: a free torus, no wedge
  std::vector<Rgba> colors;                    // 2 per torus: atom 0 side, atom 1 side
  render::SphereStyle style;
  std::size_t count() const { return center_major.size(); }
};

/// Concave spherical triangles of a solvent excluded surface (render::SphericalTriangleBatch).
struct SphericalTriangleData {
  glm::dvec3 origin{0.0};
  std::vector<glm::vec4> probe;                // xyz centre relative to origin, w = probe radius
  std::vector<glm::vec3> vertices;             // 3 per triangle: the contact points, relative to origin
  std::vector<Rgba> colors;                    // 3 per triangle, one per vertex
  std::vector<glm::uvec2> cutting_range;       // per triangle: first, count in cutting_probes
  std::vector<glm::vec4> cutting_probes;       // xyz relative to origin, w = radius
  render::SphereStyle style;
  std::size_t count() const { return probe.size(); }
};

/// Hyperstreamline tubelets (render::TubeletBatch, docs/tubelets.md).
struct TubeletData {
  glm::dvec3 origin{0.0};
  std::vector<glm::vec4> center_length;        // xyz relative to origin, w = length between the ellipse centres
  std::vector<glm::vec4> orientation;          // unit quaternion (x, y, z, w), local -> world
  std::vector<glm::vec4> radii;                // r1 left, r2 left, r1 right, r2 right
  std::vector<glm::vec4> plane_left;           // local outward normal of E_l, w = dl_left
  std::vector<glm::vec4> plane_right;          // the same for E_r, w = dl_right
  std::vector<float> rho_right;                // rad
  std::vector<Rgba> colors;                    // 2 per tubelet
  render::TubeletStyle style;
  std::size_t count() const { return center_length.size(); }
};

/// Drawn in this order: meshes, lines, spheres, cylinders, tori, spherical triangles, tubelets.
struct LayerBatches {
  std::vector<MeshData> meshes;
  std::vector<LineData> lines;
  std::vector<SphereData> spheres;
  std::vector<CylinderData> cylinders;
  std::vector<TorusData> tori;
  std::vector<SphericalTriangleData> triangles;
  std::vector<TubeletData> tubelets;
  void clear() { *this = {}; }
};

// [SECTION] layer

class LayerStack;

class Layer {
 public:
  explicit Layer(std::string type);
  virtual ~Layer();
  Layer(const Layer&) = delete;
  Layer& operator=(const Layer&) = delete;

  /// The session/registry name ("surface", "warp_diagonals", "spacefill", ...).
  virtual std::string type() const { return type_; }
  /// One line for the tree.
  virtual std::string label() const { return type_; }

  bool visible() const { return visible_; }
  void set_visible(bool v);

  /// The keys this layer owns, as session JSON, and back (validated; errors name the key).
  virtual nlohmann::json settings() const = 0;
  virtual void apply_settings(const nlohmann::json& settings) = 0;
  /// For layers saved as an entry of their own: the entry as loaded with the known keys written
  /// over it, so keys this version does not know survive a save.
  nlohmann::json save() const;
  void load(const nlohmann::json& entry);

  /// Call after editing settings in place: the batches are rebuilt on the next use.
  void touch();
  std::uint64_t settings_revision() const { return settings_revision_; }

  /// The CPU batches for the document as it is now (rebuilt when stale).
  const LayerBatches& batches();
  /// Uploads stale batches and draws them; nothing when hidden.
  void draw(const render::Renderer& renderer, const render::FrameView& frame);
  void release_gpu();

 protected:
  /// Revision of everything the batches are built from besides this layer's own settings (the
  /// document's revision, a trajectory frame, another layer's colours).
  virtual std::uint64_t source_revision() const = 0;
  virtual void build(LayerBatches& out) = 0;

 private:
  friend class LayerStack;
  struct Gpu;
  std::string type_;
  bool visible_ = true;
  std::uint64_t settings_revision_ = 0;
  std::uint64_t built_source_ = ~0ull, built_settings_ = ~0ull;
  bool uploaded_ = false;
  LayerBatches batches_;
  std::unique_ptr<Gpu> gpu_;
  nlohmann::json extra_ = nlohmann::json::object();
  LayerStack* stack_ = nullptr;
};

/// The ordered layers of one document. Any change of order, visibility or a layer's settings
/// moves revision() (layers that depend on others key on it).
class LayerStack {
 public:
  LayerStack() = default;
  LayerStack(const LayerStack&) = delete;
  LayerStack& operator=(const LayerStack&) = delete;

  Layer& add(std::unique_ptr<Layer> layer);  // on top (drawn last)
  void remove(std::size_t index);
  /// Moves the layer at `from` to position `to` (both clamped).
  void move(std::size_t from, std::size_t to);
  void clear();

  std::size_t size() const { return layers_.size(); }
  bool empty() const { return layers_.empty(); }
  Layer& operator[](std::size_t i) { return *layers_.at(i); }
  const Layer& operator[](std::size_t i) const { return *layers_.at(i); }
  /// First layer of this type name, or null.
  Layer* find(const std::string& type);
  const Layer* find(const std::string& type) const;
  template <class L>
  L* find_as() {
    for (auto& l : layers_)
      if (auto* p = dynamic_cast<L*>(l.get())) return p;
    return nullptr;
  }
  template <class L>
  std::vector<L*> all_of() const {
    std::vector<L*> out;
    for (auto& l : layers_)
      if (auto* p = dynamic_cast<L*>(l.get())) out.push_back(p);
    return out;
  }

  std::uint64_t revision() const { return revision_; }
  void touch() { ++revision_; }
  void draw(const render::Renderer& renderer, const render::FrameView& frame);
  void release_gpu();

 private:
  std::vector<std::unique_ptr<Layer>> layers_;
  std::uint64_t revision_ = 0;
};

/// Combines revisions into one key (only equality matters).
inline std::uint64_t combine_revisions(std::uint64_t a, std::uint64_t b) { return a * 0x9E3779B97F4A7C15ull ^ (b + 0x7F4A7C15ull); }

}  // namespace tessera::app
