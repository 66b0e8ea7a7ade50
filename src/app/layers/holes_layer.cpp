#include "tessera/app/layers/holes_layer.hpp"

#include <algorithm>
#include <cstdint>

#include "tessera/app/mesh_document.hpp"
#include "tessera/io/params_json.hpp"

namespace tessera::app {

namespace {

std::int64_t loop_key(const fe::FeModel& m, const fe::BoundaryLoop& loop) {
  std::int64_t key = INT64_MAX;
  for (std::int32_t v : loop.nodes) key = std::min(key, m.node_id(std::size_t(v)));
  return key;
}

}  // namespace

nlohmann::json HolesLayer::settings() const {
  nlohmann::json j = io::write_fields(fe::hole_fields, params_);
  if (!rejected_.empty()) j["rejected_loops"] = std::vector<std::int64_t>(rejected_.begin(), rejected_.end());
  return j;
}

void HolesLayer::apply_settings(const nlohmann::json& s) {
  if (!s.is_object()) return;
  fe::HoleParams p = params_;
  io::read_fields(fe::hole_fields, s, p, "session: mesh");
  std::set<std::int64_t> rejected;
  if (s.contains("rejected_loops")) {
    if (!s["rejected_loops"].is_array()) throw Error(StatusCode::invalid_input, "session: mesh: rejected_loops must be a list of node ids");
    for (const auto& v : s["rejected_loops"]) {
      if (!v.is_number_integer()) throw Error(StatusCode::invalid_input, "session: mesh: rejected_loops must be a list of node ids");
      rejected.insert(v.get<std::int64_t>());
    }
  }
  params_ = p;
  rejected_ = std::move(rejected);
  touch();
}

void HolesLayer::set_rejected(const fe::BoundaryLoop& loop, bool rejected) {
  const std::int64_t key = loop_key(doc_.model(), loop);
  if (rejected ? !rejected_.insert(key).second : rejected_.erase(key) == 0) return;
  touch();
}

bool HolesLayer::is_rejected(const fe::BoundaryLoop& loop) const { return rejected_.count(loop_key(doc_.model(), loop)) > 0; }

std::uint64_t HolesLayer::source_revision() const { return doc_.revision(); }

const fe::HoleResult& HolesLayer::require_holes() {
  return holes_.require({doc_.model().revision(), settings_revision()}, [&] {
    fe::HoleResult r = fe::detect_holes(doc_.model(), params_);
    for (auto& loop : r.loops)
      if (loop.kind == fe::LoopClass::hole && rejected_.count(loop_key(doc_.model(), loop))) {
        loop.kind = fe::LoopClass::rejected;
        loop.reason = "removed from the holes by the user (" + loop.reason + ")";
        --r.hole_count;
        ++r.ignored_count;
      }
    return r;
  });
}

void HolesLayer::set_highlight(int loop) {
  if (loop == highlight_) return;
  highlight_ = loop;
  touch();
}

Rgba loop_class_color(fe::LoopClass c) {
  switch (c) {
    case fe::LoopClass::hole: return pack_rgba(230, 30, 30);
    case fe::LoopClass::outer_boundary: return pack_rgba(110, 130, 170);
    case fe::LoopClass::open_chain: return pack_rgba(240, 200, 0);
    case fe::LoopClass::rejected: return pack_rgba(70, 70, 70);
    default: return pack_rgba(120, 20, 20);
  }
}

void HolesLayer::build(LayerBatches& out) {
  const fe::HoleResult& r = require_holes();
  const auto& g = doc_.require_geometry();
  LineData& lines = out.lines.emplace_back();
  lines.origin = doc_.origin();
  for (std::size_t l = 0; l < r.loops.size(); ++l) {
    const auto& loop = r.loops[l];
    const bool lit = int(l) == highlight_;
    const Rgba color = lit ? pack_rgba(255, 255, 255) : loop_class_color(loop.kind);
    const std::size_t n = loop.nodes.size(), edges = loop.closed ? n : n - 1;
    for (std::size_t e = 0; e < edges; ++e) {
      const auto a = std::uint32_t(loop.nodes[e]), b = std::uint32_t(loop.nodes[(e + 1) % n]);
      if (!g.has_edge(a, b)) continue;  // a hidden part's loops do not float in empty space
      lines.add(g.positions[a], g.positions[b], color, lit ? 6.0f : 4.0f);
    }
  }
  // The picked loop's nodes as white spheres: seen even where the surface hides its edges.
  if (highlight_ < 0 || std::size_t(highlight_) >= r.loops.size()) return;
  SphereData& marks = out.spheres.emplace_back();
  marks.origin = doc_.origin();
  const float radius = float(0.25 * (g.mean_edge_length > 0 ? g.mean_edge_length : 1.0));
  for (std::int32_t v : r.loops[std::size_t(highlight_)].nodes)
    if (std::size_t(v) < g.positions.size()) {
      marks.center_radius.push_back(glm::vec4(g.positions[std::size_t(v)], radius));
      marks.colors.push_back(pack_rgba(255, 255, 255));
    }
}

}  // namespace tessera::app
