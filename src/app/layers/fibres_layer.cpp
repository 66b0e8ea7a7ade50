#include "tessera/app/layers/fibres_layer.hpp"

#include <algorithm>
#include <cmath>

#include "tessera/app/dti_document.hpp"
#include "tessera/dti/tensor_field.hpp"
#include "tessera/dti/tensor_math.hpp"
#include "tessera/io/params_json.hpp"

namespace tessera::app {

const char* to_string(FibreMode m) { return m == FibreMode::tubelets ? "tubelets" : "streamlines"; }
const char* to_string(FibreColoring c) { return c == FibreColoring::direction ? "direction" : "westin"; }

namespace {
std::uint8_t channel(double v) { return std::uint8_t(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); }
}  // namespace

Rgba westin_color(double cl, double cp, double cs) {
  // green (0,1,0), yellow (1,1,0), red (1,0,0): r = cp + cs, g = cl + cp.
  const double s = std::max(1e-12, cl + cp + cs);
  return pack_rgba(channel((cp + cs) / s), channel((cl + cp) / s), 0);
}

Rgba direction_color(double dx, double dy, double dz) {
  const double n = std::sqrt(dx * dx + dy * dy + dz * dz);
  if (!(n > 0)) return pack_rgba(128, 128, 128);
  return pack_rgba(channel(std::abs(dx) / n), channel(std::abs(dy) / n), channel(std::abs(dz) / n));
}

std::string FibresLayer::label() const {
  const dti::Tracks* t = doc_.tracks();
  std::string s = std::string(to_string(settings_.mode)) + " by " + to_string(settings_.coloring);
  if (!t) return s + " (not tracked yet)";
  return s + " (" + std::to_string(t->track_count()) + " tracks)";
}

nlohmann::json FibresLayer::settings() const { return io::write_fields(fibres_fields, settings_); }

void FibresLayer::apply_settings(const nlohmann::json& s) {
  FibresSettings next = settings_;
  io::read_fields(fibres_fields, s, next, "session: fibres");
  settings_ = next;
  touch();
}

std::uint64_t FibresLayer::source_revision() const { return doc_.revision(); }

void FibresLayer::build(LayerBatches& out) {
  const dti::Tracks* tracks = doc_.tracks();
  if (!tracks || tracks->points.empty()) return;
  const glm::dvec3 origin = doc_.origin();
  const dti::TensorField field(doc_.volume(), dti::TensorInterpolation::trilinear);
  auto color_of = [&](const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
    if (settings_.coloring == FibreColoring::direction) return direction_color(b.x() - a.x(), b.y() - a.y(), b.z() - a.z());
    Eigen::Matrix3d t;
    if (!field.sample_world(0.5 * (a + b).cast<double>(), t)) return pack_rgba(255, 0, 0);
    const dti::Westin w = dti::westin(dti::eigensystem(t).values);
    return westin_color(w.linear, w.planar, w.spherical);
  };
  // Tubelets need the render pass of §3.7.4; until a document draws them the lines stand in.
  LineData lines;
  lines.origin = origin;
  for (std::size_t k = 0; k < tracks->track_count(); ++k)
    for (std::uint64_t p = tracks->offsets[k] + 1; p < tracks->offsets[k + 1]; ++p) {
      const Eigen::Vector3f& a = tracks->points[p - 1];
      const Eigen::Vector3f& b = tracks->points[p];
      lines.add(glm::vec3(glm::dvec3(a.x(), a.y(), a.z()) - origin), glm::vec3(glm::dvec3(b.x(), b.y(), b.z()) - origin), color_of(a, b),
                settings_.line_width_px);
    }
  out.lines.push_back(std::move(lines));
}

}  // namespace tessera::app
