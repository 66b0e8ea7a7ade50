#include "tessera/app/mesh_document.hpp"

#include <algorithm>
#include <sstream>

#include "tessera/app/layers/quality_layer.hpp"
#include "tessera/app/layers/registry.hpp"
#include "tessera/app/layers/surface_layer.hpp"
#include "tessera/core/status.hpp"
#include "tessera/io/fe/quality_json.hpp"
#include "tessera/io/params_json.hpp"

namespace tessera::app {

using nlohmann::json;

namespace {

// Overlay layers whose visibility older sessions store as one boolean each.
constexpr const char* kOverlayKeys[] = {"boundary_edges", "nonmanifold_edges", "warp_diagonals"};

}  // namespace

MeshDocument::MeshDocument(std::shared_ptr<fe::FeModel> model) : model_(std::move(model)), saved_revision_(model_->revision()) {
  for (const char* type : {"surface", "quality", "boundary_edges", "nonmanifold_edges", "warp_diagonals"}) {
    Layer& l = layers_.add(make_mesh_layer(type, *this));
    l.set_visible(std::string(type) == "surface");
  }
}

MeshDocument::~MeshDocument() = default;

io::FeWriteResult MeshDocument::save(const std::filesystem::path& target) {
  auto r = io::write_fe_model(*model_, target);
  path = std::filesystem::absolute(target);
  saved_revision_ = model_->revision();
  return r;
}

// [SECTION] layers

SurfaceLayer& MeshDocument::surface() {
  if (auto* s = layers_.find_as<SurfaceLayer>()) return *s;
  layers_.add(make_mesh_layer("surface", *this));
  layers_.move(layers_.size() - 1, 0);
  return *layers_.find_as<SurfaceLayer>();
}

QualityLayer& MeshDocument::quality_colors() {
  if (auto* q = layers_.find_as<QualityLayer>()) return *q;
  layers_.add(make_mesh_layer("quality", *this)).set_visible(false);
  return *layers_.find_as<QualityLayer>();
}

std::vector<Rgba> MeshDocument::element_colors() {
  for (auto* q : layers_.all_of<QualityLayer>())
    if (q->visible()) return q->element_colors();
  return surface().element_colors();
}

// [SECTION] view state

void MeshDocument::set_parts(PartFilter parts) {
  parts_ = std::move(parts);
  ++parts_revision_;
}

bool MeshDocument::part_shown(std::int64_t id) const {
  auto has = [id](const std::vector<std::int64_t>& v) { return std::find(v.begin(), v.end(), id) != v.end(); };
  return !has(parts_.hidden) && (parts_.isolated.empty() || has(parts_.isolated));
}

void MeshDocument::set_quality_profile(const fe::QualityProfile& profile) {
  profile_ = profile;
  ++profile_revision_;
}

std::uint64_t MeshDocument::revision() const {
  selection();  // emptied first where the model's counts changed, which moves selection_revision_
  std::uint64_t r = combine_revisions(model_->revision(), parts_revision_);
  r = combine_revisions(r, profile_revision_);
  return combine_revisions(r, selection_revision_);
}

glm::dvec3 MeshDocument::origin() const {
  const Bounds& b = model_bounds_.require(model_->revision(), [&] { return model_->bounds(); });
  return b.empty() ? glm::dvec3(0) : b.center();
}

Bounds MeshDocument::bounds() const {
  const Bounds& all = model_bounds_.require(model_->revision(), [&] { return model_->bounds(); });
  if (parts_.hidden.empty() && parts_.isolated.empty()) return all;
  return shown_bounds_.require(view_key(), [&] {
    const auto& shown = require_shown_shells();
    Bounds b;
    for (std::size_t s = 0; s < shown.size(); ++s) {
      if (!shown[s]) continue;
      const auto c = model_->shell_corners(s);
      for (int k = 0; k < model_->shell_corner_count(s); ++k) b.add(model_->node_position(std::size_t(c[k])));
    }
    return b.empty() ? all : b;
  });
}

// [SECTION] derived data

const fe::QualityAnalysis& MeshDocument::require_quality() const {
  return quality_.require({model_->revision(), profile_revision_}, [&] { return fe::analyze_quality(*model_, {.profile = profile_}); });
}

const fe::TopologyResult& MeshDocument::require_topology() const {
  return topology_.require(model_->revision(), [&] { return fe::analyze_topology(*model_, {.collect_loops = false}); });
}

const std::vector<std::uint8_t>& MeshDocument::require_shown_shells() const {
  return shown_.require(view_key(), [&] { return fe::shown_shells(*model_, parts_.hidden, parts_.isolated); });
}

const fe::MeshGeometry& MeshDocument::require_geometry() const {
  return geometry_.require(view_key(), [&] {
    return fe::extract_geometry(*model_, {.shown_shells = require_shown_shells(), .origin = origin()});
  });
}

const TriangleBvh& MeshDocument::require_bvh() const {
  return *bvh_.require(view_key(), [&] { return std::make_unique<TriangleBvh>(model_->node_positions(), require_geometry().triangles); });
}

MeshDocument::CacheCounts MeshDocument::cache_counts() const {
  return {quality_.compute_count(), topology_.compute_count(), geometry_.compute_count(), bvh_.compute_count()};
}

std::array<std::size_t, 3> MeshDocument::model_counts() const { return {model_->shell_count(), model_->node_count(), model_->part_count()}; }

const fe::EntitySet& MeshDocument::selection() const {
  if (const auto now = model_counts(); now != selection_counts_) {
    const bool same_parts = now[2] == selection_counts_[2];
    selection_counts_ = now;
    if (!selection_.nodes.empty() || !selection_.shells.empty()) {
      selection_.nodes.clear(), selection_.shells.clear();
      selection_.parts = same_parts ? selection_parts_ : std::vector<std::int32_t>{};
      ++selection_revision_;
    } else if (!same_parts && !selection_.parts.empty()) {
      selection_.parts.clear();
      ++selection_revision_;
    }
  }
  return selection_;
}

void MeshDocument::set_selection(fe::EntitySet selection) {
  selection_ = std::move(selection);
  selection_counts_ = model_counts();
  selection_parts_ = selection_.parts;
  for (std::int32_t s : selection_.shells)
    if (s >= 0 && std::size_t(s) < model_->shell_count()) selection_parts_.push_back(model_->shell_part(std::size_t(s)));
  std::sort(selection_parts_.begin(), selection_parts_.end());
  selection_parts_.erase(std::unique(selection_parts_.begin(), selection_parts_.end()), selection_parts_.end());
  ++selection_revision_;
}

void MeshDocument::clear_selection() {
  selection_.nodes.clear();
  selection_.shells.clear();
  selection_counts_ = model_counts();
  selection_parts_ = selection_.parts;
  ++selection_revision_;
}

// [SECTION] session

json MeshDocument::settings() const {
  json s = json::object();
  json order = json::array();
  bool metric = false;
  for (std::size_t i = 0; i < layers_.size(); ++i) {
    const Layer& l = layers_[i];
    s.update(l.settings());
    order.push_back({{"type", l.type()}, {"visible", l.visible()}});
    metric |= l.type() == "quality" && l.visible();
  }
  if (metric) {  // what older sessions say; the surface's own choice comes back when metric colours go
    s["surface_color_by"] = s["color_by"];
    s["color_by"] = "metric";
  }
  for (const char* key : kOverlayKeys) {
    const Layer* l = layers_.find(key);
    s[key] = l && l->visible();
  }
  s["layers"] = order;
  io::write_fields(part_filter_fields, parts_, s);
  s["quality_profile"] = fe::to_json(profile_);
  return s;
}

void MeshDocument::apply_settings(const json& s) {
  if (!s.is_object()) return;
  if (s.contains("layers")) {  // order, presence and visibility; settings stay flat in the entry
    if (!s["layers"].is_array()) throw Error(StatusCode::invalid_input, "session: mesh \"layers\" must be an array");
    std::vector<std::pair<std::string, bool>> wanted;
    for (const json& e : s["layers"]) {
      if (!e.is_object() || !e.contains("type") || !e["type"].is_string())
        throw Error(StatusCode::invalid_input, "session: every mesh layer needs a \"type\" string");
      wanted.emplace_back(e["type"].get<std::string>(), e.value("visible", true));
      (void)make_mesh_layer(wanted.back().first, *this);  // throws naming an unknown type, stack untouched
    }
    layers_.clear();
    for (auto& [type, vis] : wanted) layers_.add(make_mesh_layer(type, *this)).set_visible(vis);
  }
  json own = s;
  if (s.contains("surface_color_by")) own["color_by"] = s["surface_color_by"];
  for (std::size_t i = 0; i < layers_.size(); ++i) layers_[i].apply_settings(own);
  if (s.value("color_by", "") == "metric") quality_colors().set_visible(true);
  else if (auto* q = layers_.find_as<QualityLayer>(); q && s.contains("color_by")) q->set_visible(false);
  for (const char* key : kOverlayKeys) {
    if (!s.contains(key)) continue;
    Layer* l = layers_.find(key);
    if (!l && s[key].get<bool>()) l = &layers_.add(make_mesh_layer(key, *this));
    if (l) l->set_visible(s[key].get<bool>());
  }
  PartFilter parts = parts_;
  io::read_fields(part_filter_fields, s, parts, "session: mesh");
  set_parts(std::move(parts));
  if (s.contains("quality_profile")) set_quality_profile(fe::quality_profile_from_json(s["quality_profile"], "session quality_profile"));
}

std::string MeshDocument::summary() const {
  const fe::FeModel& m = *model_;
  std::size_t quads = 0;
  for (std::size_t s = 0; s < m.shell_count(); ++s) quads += m.shell_corner_count(s) == 4;
  Bounds b = m.bounds();
  std::ostringstream o;
  o << m.node_count() << " nodes, " << m.shell_count() << " shells (" << quads << " quads, "
    << m.shell_count() - quads << " triangles), " << m.part_count() << " parts";
  if (!b.empty())
    o << ", bounds [" << b.lo.x << " " << b.lo.y << " " << b.lo.z << "] .. [" << b.hi.x << " " << b.hi.y << " " << b.hi.z << "]";
  return o.str();
}

}  // namespace tessera::app
