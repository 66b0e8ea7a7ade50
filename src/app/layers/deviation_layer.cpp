#include "tessera/app/layers/deviation_layer.hpp"

#include <cmath>
#include <filesystem>

#include "tessera/app/mesh_document.hpp"
#include "tessera/core/palette.hpp"
#include "tessera/core/status.hpp"
#include "tessera/io/fe/fe_io.hpp"
#include "tessera/io/params_json.hpp"

namespace tessera::app {

using nlohmann::json;

DeviationLayer::DeviationLayer(MeshDocument& doc) : Layer("deviation"), doc_(doc) {
  // Built once here: the reference does not change while the model is edited.
  solver_ = std::make_shared<const fe::DeviationSolver>(fe::shell_surface(doc.model()));
  reference_label_ = doc.modified() ? "the model when the map was added" : "the mesh as loaded";
}

std::string DeviationLayer::label() const { return "deviation map: against " + reference_label_; }

json DeviationLayer::settings() const {
  json s = io::write_fields(fe::deviation_fields, params_);
  if (!reference_path_.empty()) s["reference"] = reference_path_;  // made relative to the session on save
  return s;
}

void DeviationLayer::apply_settings(const json& s) {
  if (!s.is_object()) return;
  fe::DeviationParams p = params_;
  io::read_fields(fe::deviation_fields, s, p, "session: deviation");
  if (s.contains("reference") && !s["reference"].is_string())
    throw Error(StatusCode::invalid_input, "session: deviation: \"reference\": expected the path of a deck, got " + s["reference"].dump());
  params_ = p;
  if (s.contains("reference") && s["reference"].get<std::string>() != reference_path_) set_reference_file(s["reference"].get<std::string>());
  else if (!reference_path_.empty()) set_result(compute());  // new limits or sampling: measure again
  touch();
}

void DeviationLayer::set_reference_file(const std::string& path) {
  fe::FeModel reference;
  try {
    reference = io::read_fe_model(path);
  } catch (const std::exception& e) {
    throw Error(StatusCode::invalid_input, std::string("session: deviation: \"reference\": ") + e.what());
  }
  if (reference.shell_count() == 0)
    throw Error(StatusCode::invalid_input, "session: deviation: \"reference\": " + path + ": no shell elements to measure against");
  set_reference(fe::shell_surface(reference), std::filesystem::path(path).filename().string());
  reference_path_ = path;
  set_result(compute());
}

void DeviationLayer::set_reference(fe::TriangleSurface reference, std::string label) {
  solver_ = std::make_shared<const fe::DeviationSolver>(std::move(reference));
  reference_label_ = std::move(label);
  result_.reset();
  touch();
}

std::function<fe::DeviationResult(Progress&)> DeviationLayer::prepare() const {
  auto current = std::make_shared<const fe::TriangleSurface>(fe::shell_surface(doc_.model()));
  return [solver = solver_, current, params = params_](Progress& p) { return solver->measure(*current, params, p); };
}

void DeviationLayer::set_result(fe::DeviationResult result) {
  result_ = std::move(result);
  result_model_revision_ = doc_.model().revision();
  touch();
}

bool DeviationLayer::stale() const { return result_ && result_model_revision_ != doc_.model().revision(); }

Rgba DeviationLayer::color_of(double d) const {
  const double lo = params_.lower.value_or(0.0);
  const double hi = params_.upper ? *params_.upper : result_ ? result_->upper : lo;
  if (std::isnan(d) || d <= lo) return neutral;
  return ramp_color(Ramp::viridis, hi > lo ? (d - lo) / (hi - lo) : 1.0);
}

std::uint64_t DeviationLayer::source_revision() const { return doc_.revision(); }

void DeviationLayer::build(LayerBatches& out) {
  if (!result_ || !result_->status.ok()) return;
  const fe::MeshGeometry& g = doc_.require_geometry();
  MeshData& mesh = out.meshes.emplace_back();
  mesh.origin = doc_.origin();
  mesh.positions = g.positions;
  mesh.normals = g.normals;
  mesh.triangles = g.triangles;
  mesh.vertex_colors.resize(g.positions.size(), neutral);
  const auto& d = result_->node_distances;
  for (std::size_t n = 0; n < mesh.vertex_colors.size() && n < d.size(); ++n) mesh.vertex_colors[n] = color_of(d[n]);
  mesh.style.smooth = true;
  mesh.style.color_source = render::ColorSource::vertex;
  mesh.style.offset_for_lines = true;  // at the surface's depth (LEQUAL): drawn over its fill, under its edges
}

}  // namespace tessera::app
