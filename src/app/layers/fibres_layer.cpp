#include "tessera/app/layers/fibres_layer.hpp"

#include <algorithm>
#include <cmath>

#include "tessera/app/dti_document.hpp"
#include "tessera/dti/tubelets.hpp"
#include "tessera/io/params_json.hpp"

namespace tessera::app {

const char* to_string(FibreMode m) { return m == FibreMode::tubelets ? "tubelets" : "streamlines"; }
const char* to_string(FibreColoring c) { return c == FibreColoring::direction ? "direction" : "westin"; }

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
  tubelets_ = 0;
  const dti::Tracks* tracks = doc_.tracks();
  if (!tracks || tracks->points.empty()) return;
  const std::vector<dti::Tensor6>& tensors = doc_.point_tensors();
  const auto coloring = settings_.coloring == FibreColoring::direction ? dti::TubeletColoring::direction : dti::TubeletColoring::westin;
  const glm::dvec3 origin = doc_.origin();
  if (settings_.mode == FibreMode::streamlines) {
    dti::StreamlineArrays s = dti::build_streamlines(*tracks, tensors, coloring, origin);
    LineData lines;
    lines.origin = origin;
    lines.positions = std::move(s.positions);
    lines.colors = std::move(s.colors);
    lines.widths_px.assign(lines.colors.size(), settings_.line_width_px);
    out.lines.push_back(std::move(lines));
    return;
  }
  const std::vector<dti::Tubelet> tubelets =
      dti::build_tubelets(*tracks, tensors, {.radius_scale = settings_.radius_scale, .coloring = coloring});
  dti::TubeletArrays a = dti::to_arrays(tubelets, origin);
  TubeletData t;
  t.origin = origin;
  t.center_length = std::move(a.center_length);
  t.orientation = std::move(a.orientation);
  t.radii = std::move(a.radii);
  t.plane_left = std::move(a.plane_left);
  t.plane_right = std::move(a.plane_right);
  t.rho_right = std::move(a.rho_right);
  t.colors = std::move(a.colors);
  tubelets_ = t.count();
  out.tubelets.push_back(std::move(t));
}

}  // namespace tessera::app
