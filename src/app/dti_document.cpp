#include "tessera/app/dti_document.hpp"

#include <cctype>
#include <cstdio>

#include "tessera/app/dti_loading.hpp"
#include "tessera/app/layers/fa_slice_layer.hpp"
#include "tessera/app/layers/fibres_layer.hpp"
#include "tessera/app/layers/registry.hpp"
#include "tessera/core/status.hpp"
#include "tessera/dti/tensor_field.hpp"
#include "tessera/dti/tracking_fields.hpp"
#include "tessera/io/params_json.hpp"
#include "tessera/io/dti/trk.hpp"
#include "tessera/io/dti/trx.hpp"

namespace tessera::app {

using nlohmann::json;

DtiDocument::DtiDocument(std::shared_ptr<const dti::TensorVolume> volume)
    : volume_(std::move(volume)), fa_(std::make_unique<dti::ScalarVolume>(dti::fa_volume(*volume_))) {
  for (std::uint8_t m : volume_->mask) masked_in_ += m != 0;
  layers_.add(make_dti_layer("fa_slice", *this));
  layers_.add(make_dti_layer("fibres", *this));
}

DtiDocument::~DtiDocument() = default;

Bounds DtiDocument::bounds() const {
  Bounds b;
  const auto& d = volume_->grid.dims;
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d ijk((c & 1) ? d[0] - 0.5 : -0.5, (c & 2) ? d[1] - 0.5 : -0.5, (c & 4) ? d[2] - 0.5 : -0.5);
    const Eigen::Vector3d p = volume_->grid.to_world(ijk);
    b.add(glm::dvec3(p.x(), p.y(), p.z()));
  }
  return b;
}

glm::dvec3 DtiDocument::origin() const { return bounds().center(); }

json DtiDocument::settings() const {
  json layers = json::array();
  for (std::size_t i = 0; i < layers_.size(); ++i) {
    json e = layers_[i].save();
    e["type"] = layers_[i].type();
    layers.push_back(e);
  }
  json s = {{"layers", layers}};
  json t = io::write_fields(dti::tracking_fields, tracking);
  t["seeds"] = seeds;
  s["tracking"] = t;
  if (!tracks_source_.empty()) s["tracks"] = tracks_source_;  // made relative by the workbench
  else if (tracks_) s["tracked"] = true;                      // tracked again on load: cheaper than a file beside the session
  return s;
}

void DtiDocument::apply_settings(const json& s) {
  if (!s.is_object()) return;
  if (s.contains("layers")) {
    if (!s["layers"].is_array()) throw Error(StatusCode::invalid_input, "session: \"layers\" must be an array");
    std::vector<std::unique_ptr<Layer>> fresh;  // all or nothing
    for (const json& j : s["layers"]) {
      fresh.push_back(make_dti_layer(j.is_object() ? j.value("type", "") : "", *this));
      fresh.back()->load(j);
    }
    layers_.clear();
    for (auto& l : fresh) layers_.add(std::move(l));
  }
  if (s.contains("tracking")) {
    const json& t = s["tracking"];
    if (!t.is_object()) throw Error(StatusCode::invalid_input, "session: \"tracking\" must be an object");
    dti::TrackingParams next = tracking;
    json fields = t;
    fields.erase("seeds");
    io::read_fields(dti::tracking_fields, fields, next, "session: tracking");
    std::string next_seeds = seeds;
    if (t.contains("seeds")) {
      if (!t["seeds"].is_string()) throw Error(StatusCode::invalid_input, "session: tracking.seeds must be a string");
      next_seeds = t["seeds"].get<std::string>();
      dti::ScalarVolume probe;
      (void)parse_seed_spec(next_seeds, probe);  // refused here, not at the first run
    }
    tracking = next;
    seeds = next_seeds;
  }
  if (s.value("tracked", false) && !s.contains("tracks")) {
    dti::TrackingResult r = run_tracking(Progress::none());
    if (!r.status.ok()) throw Error(r.status.code, path.string() + ": tracking: " + r.status.message);
    set_tracks(std::move(r));
  }
  if (s.contains("tracks")) {
    if (!s["tracks"].is_string()) throw Error(StatusCode::invalid_input, "session: \"tracks\" must be a file name");
    attach_tracks(s["tracks"].get<std::string>());
  }
}

std::string DtiDocument::summary() const {
  const auto& d = volume_->grid.dims;
  const Eigen::Vector3d sp = volume_->grid.spacing();
  char buf[200];
  std::snprintf(buf, sizeof buf, "%dx%dx%d tensors of %.3gx%.3gx%.3g mm, %zu inside the mask", d[0], d[1], d[2], sp[0], sp[1], sp[2], masked_in_);
  std::string s = buf;
  if (volume_->rejected_voxels) s += ", " + std::to_string(volume_->rejected_voxels) + " rejected";
  if (tracks_) s += ", " + std::to_string(tracks_->track_count()) + " tracks";
  return s;
}

void DtiDocument::set_tracks(dti::TrackingResult result) {
  tracks_ = std::move(result.tracks);
  stats_ = result.stats;
  tracks_source_.clear();
  ++revision_;
  layers_.touch();
}

dti::TrackingResult DtiDocument::run_tracking(Progress& progress) const {
  dti::ScalarVolume mask;
  const dti::SeedSpec spec = parse_seed_spec(seeds, mask);
  return dti::track_streamlines(*volume_, spec, tracking, progress);
}

const std::vector<dti::Tensor6>& DtiDocument::point_tensors() const {
  if (point_tensors_revision_ == revision_) return point_tensors_;
  point_tensors_.clear();
  if (tracks_) {
    const dti::TensorField trilinear(*volume_, dti::TensorInterpolation::trilinear);
    const dti::TensorField nearest(*volume_, dti::TensorInterpolation::nearest);
    point_tensors_.reserve(tracks_->points.size());
    for (const Eigen::Vector3f& p : tracks_->points) {
      Eigen::Matrix3d t = Eigen::Matrix3d::Zero();
      const Eigen::Vector3d w = p.cast<double>();
      if (!trilinear.sample_world(w, t)) (void)nearest.sample_world(w, t);  // a track end just past the mask
      point_tensors_.push_back(dti::Tensor6::from_matrix(t));
    }
  }
  point_tensors_revision_ = revision_;
  return point_tensors_;
}

dti::Tracks read_tracks(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".trx" ? io::dti::read_trx(path) : io::dti::read_trk(path);
}

void DtiDocument::attach_tracks(const std::filesystem::path& path) { attach_tracks(path, read_tracks(path)); }

void DtiDocument::attach_tracks(const std::filesystem::path& path, dti::Tracks tracks) {
  tracks_ = std::move(tracks);
  stats_.reset();
  tracks_source_ = std::filesystem::absolute(path).string();
  ++revision_;
  layers_.touch();
}

}  // namespace tessera::app
