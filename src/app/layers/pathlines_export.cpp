// The pathlines layer's export: the same paths, clusters and edges the layer draws.
#include "tessera/app/layers/pathlines_export.hpp"

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tessera/app/layers/pathlines_layer.hpp"
#include "tessera/core/status.hpp"
#include "tessera/io/atomic_file.hpp"
#include "tessera/io/mol/pathline_export.hpp"

namespace tessera::app {

namespace {

struct Shown {
  bool paths_shown = false;
  const std::vector<std::vector<glm::vec3>>* direct = nullptr;  // direct mode's smoothed paths (the layer's)
  std::optional<mol::PathlineClusterResult> clusters;           // clustered mode: edges as drawn
  /// Smoothed, one per layer path; null when not shown. Not stored: `clusters` moves with Shown.
  const std::vector<std::vector<glm::vec3>>* paths() const {
    return !paths_shown ? nullptr : clusters ? &clusters->smoothed : direct;
  }
};

Shown shown(PathlinesLayer& layer) {
  if (!layer.pathlines() || layer.paths().empty()) throw Error(StatusCode::invalid_input, "pathlines: nothing to export: no paths extracted yet");
  Shown s;
  const auto& rep = layer.representation();
  const bool clustered = rep.mode == PathlineMode::clustered;
  if (clustered) {
    const mol::PathlineClusterResult& c = layer.require_clusters();
    if (!c.status.ok()) {
      std::string m = "pathlines: clustering failed: ";
      m.append(c.status.message);
      throw Error(c.status.code, m);
    }
    s.clusters = c;
    for (auto& e : s.clusters->edges)  // the guard's straight line, as add_clusters draws it
      if (!plausible_bezier(e.bezier)) e.bezier = {e.bezier[0], e.bezier[0] + (e.bezier[3] - e.bezier[0]) / 3.0,
                                                    e.bezier[0] + 2.0 * (e.bezier[3] - e.bezier[0]) / 3.0, e.bezier[3]};
    s.paths_shown = rep.show_paths;
  } else {
    s.paths_shown = true;
    s.direct = &layer.require_smoothed();
  }
  return s;
}

/// The molecule of each layer path, in the layer's order (molecules, then visits).
std::vector<const mol::SolventPath*> molecules_of(const PathlinesLayer& layer) {
  std::vector<const mol::SolventPath*> m;
  for (const auto& sp : layer.pathlines()->molecules)
    for (std::size_t k = 0; k < sp.visits.size(); ++k) m.push_back(&sp);
  return m;
}

PathlinesExportCounts counts(const Shown& s) {
  return {.paths = s.paths() ? s.paths()->size() : 0, .clusters = s.clusters ? s.clusters->clusters.size() : 0,
          .edges = s.clusters ? s.clusters->edges.size() : 0};
}

}  // namespace

PathlinesExportCounts export_pathlines_pymol(PathlinesLayer& layer, const std::filesystem::path& path) {
  const Shown s = shown(layer);
  const auto mols = molecules_of(layer);
  io::PymolPathlineScene scene;
  scene.frame_count = std::max<std::size_t>(layer.pathlines()->frames, 1);
  scene.clusters = s.clusters ? &*s.clusters : nullptr;
  // The thin paths under the clusters are drawn at 0.4 of the tube radius (add_tubes).
  scene.path_radius = layer.representation().tube_radius * (s.clusters ? 0.4 : 1.0);
  scene.edge_samples = std::max(2, layer.representation().edge_samples);
  if (const auto* paths = s.paths())
    for (std::size_t i = 0; i < paths->size() && i < mols.size(); ++i)
      scene.paths.push_back({.positions = (*paths)[i], .first_frame = layer.paths()[i]->path_first_frame, .resid = mols[i]->resid});
  io::write_pymol_pathlines(path, scene);
  return counts(s);
}

PathlinesExportCounts export_pathlines_json(PathlinesLayer& layer, const std::filesystem::path& path) {
  const Shown s = shown(layer);
  const auto mols = molecules_of(layer);
  const mol::PathlineResult& r = *layer.pathlines();
  nlohmann::json paths = nlohmann::json::array();
  if (const auto* shown_paths = s.paths())
    for (std::size_t i = 0; i < shown_paths->size() && i < mols.size(); ++i) {
      const mol::Pathline& v = *layer.paths()[i];
      nlohmann::json pos = nlohmann::json::array();
      for (const auto& x : (*shown_paths)[i]) pos.push_back({x.x, x.y, x.z});
      paths.push_back({{"resid", mols[i]->resid}, {"resname", mols[i]->resname}, {"first_frame", v.first_frame},
                       {"last_frame", v.last_frame}, {"path_first_frame", v.path_first_frame}, {"positions", std::move(pos)}});
    }
  nlohmann::json j = {{"frames", r.frames}, {"frame_dt_ps", r.frame_dt_ps},
                      {"smooth_half_width", layer.cluster_params().smooth_half_width}, {"path_count", paths.size()},
                      {"paths", std::move(paths)}};
  if (s.clusters) {
    nlohmann::json cl = nlohmann::json::array(), ed = nlohmann::json::array();
    for (const auto& c : s.clusters->clusters)
      cl.push_back({{"centre", {c.centre.x, c.centre.y, c.centre.z}}, {"radius", c.radius}, {"helper", c.helper},
                    {"vertices", c.vertex_count}, {"paths", c.path_count}});
    for (const auto& e : s.clusters->edges) {
      nlohmann::json b = nlohmann::json::array();
      for (const auto& p : e.bezier) b.push_back({p.x, p.y, p.z});
      ed.push_back({{"from", e.from}, {"to", e.to}, {"weight", e.weight}, {"bezier", std::move(b)}});
    }
    j["clusters"] = std::move(cl);
    j["edges"] = std::move(ed);
  }
  io::write_file_atomic(path, j.dump(1));
  return counts(s);
}

}  // namespace tessera::app
