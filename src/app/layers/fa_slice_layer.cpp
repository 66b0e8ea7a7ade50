#include "tessera/app/layers/fa_slice_layer.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "tessera/app/dti_document.hpp"
#include "tessera/app/layers/fibres_layer.hpp"
#include "tessera/dti/tensor_math.hpp"
#include "tessera/io/params_json.hpp"

namespace tessera::app {

const char* to_string(SliceColoring c) { return c == SliceColoring::fa ? "fa" : "direction"; }

std::string FaSliceLayer::label() const {
  static const char* axes[] = {"i", "j", "k"};
  return std::string("FA slice ") + axes[std::clamp(settings_.axis, 0, 2)] + " = " + std::to_string(slice_index());
}

nlohmann::json FaSliceLayer::settings() const { return io::write_fields(fa_slice_fields, settings_); }

void FaSliceLayer::apply_settings(const nlohmann::json& s) {
  FaSliceSettings next = settings_;
  io::read_fields(fa_slice_fields, s, next, "session: fa_slice");
  settings_ = next;
  touch();
}

int FaSliceLayer::slice_index() const {
  const int n = doc_.volume().grid.dims[std::clamp(settings_.axis, 0, 2)];
  return settings_.index < 0 ? n / 2 : std::min(settings_.index, n - 1);
}

void FaSliceLayer::build(LayerBatches& out) {
  const dti::TensorVolume& v = doc_.volume();
  const dti::ScalarVolume& fa = doc_.fa();
  const int axis = std::clamp(settings_.axis, 0, 2), u = (axis + 1) % 3, w = (axis + 2) % 3;
  const int slice = slice_index();
  if (v.grid.dims[axis] <= 0) return;
  MeshData m;
  m.origin = doc_.origin();
  m.style.smooth = false;
  m.style.color_source = render::ColorSource::triangle;
  m.style.offset_for_lines = true;
  m.style.ambient = 1.0f;  // a map, not a surface: unlit
  m.style.specular = 0.0f;
  auto corner = [&](double a, double b) {
    Eigen::Vector3d ijk;
    ijk[axis] = slice;
    ijk[u] = a;
    ijk[w] = b;
    const Eigen::Vector3d p = v.grid.to_world(ijk);
    return glm::vec3(glm::dvec3(p.x(), p.y(), p.z()) - m.origin);
  };
  for (int b = 0; b < v.grid.dims[w]; ++b)
    for (int a = 0; a < v.grid.dims[u]; ++a) {
      std::array<int, 3> idx{};
      idx[axis] = slice, idx[u] = a, idx[w] = b;
      const std::size_t vox = v.grid.index(idx[0], idx[1], idx[2]);
      const double f = v.mask[vox] ? double(fa.values[vox]) : 0.0;
      Rgba c = pack_rgba(0, 0, 0);
      if (f >= settings_.opacity_floor && f > 0) {
        if (settings_.coloring == SliceColoring::fa) {
          const auto g = std::uint8_t(std::lround(std::clamp(f, 0.0, 1.0) * 255.0));
          c = pack_rgba(g, g, g);
        } else {
          const Eigen::Vector3d e1 = dti::eigensystem(v.tensors[vox]).vectors.col(0) * std::clamp(f, 0.0, 1.0);
          c = pack_rgba(std::uint8_t(std::lround(std::abs(e1.x()) * 255)), std::uint8_t(std::lround(std::abs(e1.y()) * 255)),
                        std::uint8_t(std::lround(std::abs(e1.z()) * 255)));
        }
      }
      const auto base = std::uint32_t(m.positions.size());
      for (const auto& [da, db] : {std::pair{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}}) m.positions.push_back(corner(a + da, b + db));
      m.triangles.insert(m.triangles.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
      m.triangle_colors.push_back(c);
      m.triangle_colors.push_back(c);
    }
  out.meshes.push_back(std::move(m));
}

}  // namespace tessera::app
