#include "mol_pathlines_output.hpp"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "tessera/core/status.hpp"
#include "tessera/io/atomic_file.hpp"
#include "tessera/io/mol/pathline_export.hpp"
#include "tessera/mol/solvent/pathline_smoothing.hpp"

namespace tessera::cli {
namespace {

struct VisitRef {
  const mol::SolventPath* molecule = nullptr;
  const mol::Pathline* visit = nullptr;
};

nlohmann::json xyz(const glm::dvec3& p) { return {p.x, p.y, p.z}; }

std::vector<std::vector<glm::vec3>> output_paths(const std::vector<VisitRef>& visits, int half_width) {
  std::vector<std::vector<glm::vec3>> out;
  out.reserve(visits.size());
  for (const VisitRef& v : visits) {
    if (half_width <= 0) {
      out.push_back(v.visit->positions);
      continue;
    }
    const std::vector<glm::dvec3> raw(v.visit->positions.begin(), v.visit->positions.end());
    const auto s = mol::smooth_pathline(raw, half_width);
    out.emplace_back(s.begin(), s.end());
  }
  return out;
}

}  // namespace

void write_pathline_outputs(const mol::PathlineResult& r, const UsedFrames& used, const PathlineOutputOptions& o) {
  std::vector<VisitRef> visits;
  for (const auto& s : r.molecules)
    for (const auto& v : s.visits) visits.push_back({&s, &v});

  std::vector<mol::OpeningVisit> crossings;
  for (const VisitRef& v : visits) crossings.push_back(mol::opening_visit(*v.visit, r.frames));
  const mol::PathlineOpeningResult openings = mol::find_openings(crossings, o.openings);
  throw_if_failed(openings.status);

  const int smooth = o.smooth_paths ? o.cluster.smooth_half_width : 0;
  const std::vector<std::vector<glm::vec3>> paths = output_paths(visits, smooth);

  mol::PathlineClusterResult clusters;
  double cluster_seconds = 0.0;
  if (o.run_clustering) {
    if (r.frames < 2 || !(r.frame_dt_ps > 0.0)) {
      std::string m = "--cluster needs at least two frames a positive time apart (for the speeds); frames read: ";
      m += std::to_string(r.frames);
      throw Error(StatusCode::invalid_input, m);
    }
    std::vector<mol::PathlineInput> in;
    for (const VisitRef& v : visits) in.push_back({.positions = v.visit->positions, .first_frame = v.visit->path_first_frame});
    const auto t0 = std::chrono::steady_clock::now();
    clusters = mol::cluster_pathlines(in, r.frame_dt_ps, o.cluster);
    cluster_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    throw_if_failed(clusters.status);
  }

  if (!o.csv.empty()) {
    std::ostringstream csv;
    csv << "resid,resname,first_frame,last_frame,residence_ps,path_length,entry_opening,exit_opening\n";
    for (std::size_t i = 0; i < visits.size(); ++i) {
      const auto& s = *visits[i].molecule;
      const auto& v = *visits[i].visit;
      csv << s.resid << "," << s.resname << "," << used.file_frame(v.first_frame) << "," << used.file_frame(v.last_frame) << ","
          << double(v.frames()) * r.frame_dt_ps << "," << v.length_angstrom << "," << openings.entry_opening[i] << ","
          << openings.exit_opening[i] << "\n";
    }
    io::write_file_atomic(o.csv, csv.str());
  }

  if (!o.paths_json.empty()) {
    nlohmann::json list = nlohmann::json::array();
    for (std::size_t i = 0; i < visits.size(); ++i) {
      const auto& v = *visits[i].visit;
      nlohmann::json pos = nlohmann::json::array();
      for (const glm::vec3& p : paths[i]) pos.push_back({p.x, p.y, p.z});
      list.push_back({{"resid", visits[i].molecule->resid}, {"resname", visits[i].molecule->resname},
                      {"first_frame", used.file_frame(v.first_frame)}, {"last_frame", used.file_frame(v.last_frame)},
                      {"path_first_frame", used.file_frame(v.path_first_frame)}, {"entry_opening", openings.entry_opening[i]},
                      {"exit_opening", openings.exit_opening[i]}, {"positions", pos}});
    }
    const nlohmann::json j = {{"frames", r.frames}, {"frame_dt_ps", r.frame_dt_ps}, {"smooth_half_width", smooth},
                              {"path_count", visits.size()}, {"paths", list}};
    io::write_file_atomic(o.paths_json, j.dump(1) + "\n");
  }

  if (!o.pymol.empty()) {
    io::PymolPathlineScene scene;
    scene.frame_count = r.frames;
    for (std::size_t i = 0; i < visits.size(); ++i)
      scene.paths.push_back({.positions = paths[i], .first_frame = visits[i].visit->path_first_frame, .resid = visits[i].molecule->resid});
    scene.clusters = o.run_clustering ? &clusters : nullptr;
    scene.openings = &openings;
    io::write_pymol_pathlines(o.pymol, scene);
  }

  if (o.json) {
    nlohmann::json j = {{"topology", o.top}, {"trajectory", o.traj}, {"roi", o.roi}, {"persist", o.persist},
                        {"frames", r.frames}, {"frame_dt_ps", r.frame_dt_ps}, {"solvent_molecules", r.solvent_molecules},
                        {"molecule_count", r.molecule_count}, {"path_count", r.path_count}, {"entries", r.entries},
                        {"exits", r.exits}, {"mean_residence_ps", r.mean_residence_ps}, {"seconds", o.seconds}, {"pass_seconds", o.pass_seconds},
                        {"warnings", r.warnings}, {"cluster_count", clusters.clusters.size()},
                        {"opening_distance", o.openings.merge_distance}};
    nlohmann::json ops = nlohmann::json::array();
    for (const auto& op : openings.openings)
      ops.push_back({{"centre", xyz(op.centre)}, {"points", op.point_count}, {"in", op.in_count}, {"out", op.out_count}});
    j["openings"] = ops;
    if (o.run_clustering) {
      nlohmann::json cl = nlohmann::json::array(), ed = nlohmann::json::array();
      for (const auto& c : clusters.clusters)
        cl.push_back({{"centre", xyz(c.centre)}, {"radius", c.radius}, {"helper", c.helper}, {"vertices", c.vertex_count}, {"paths", c.path_count}});
      for (const auto& e : clusters.edges) {
        nlohmann::json b = nlohmann::json::array();
        for (const auto& p : e.bezier) b.push_back(xyz(p));
        ed.push_back({{"from", e.from}, {"to", e.to}, {"weight", e.weight}, {"bezier", b}});
      }
      j["clusters"] = cl;
      j["edges"] = ed;
      j["segment_count"] = clusters.segment_count;
      j["dropped_edges"] = clusters.dropped_edges;
      j["slow_vertices"] = clusters.slow_vertices;
      j["cluster_seconds"] = cluster_seconds;
      j["cluster_params"] = {{"smooth_half_width", o.cluster.smooth_half_width}, {"slow_speed", o.cluster.slow_speed},
                             {"min_run", o.cluster.min_run}, {"coverage", o.cluster.coverage},
                             {"helper_merge_distance", o.cluster.helper_merge_distance},
                             {"drop_single_edges", o.cluster.drop_single_edges}, {"separation", o.cluster.separation}};
    }
    nlohmann::json mols = nlohmann::json::array();
    std::size_t i = 0;
    for (const auto& s : r.molecules) {
      nlohmann::json vs = nlohmann::json::array(), vo = nlohmann::json::array();
      for (const auto& v : s.visits) {
        vs.push_back({used.file_frame(v.first_frame), used.file_frame(v.last_frame)});
        vo.push_back({openings.entry_opening[i], openings.exit_opening[i]});
        ++i;
      }
      mols.push_back({{"resid", s.resid}, {"resname", s.resname}, {"visits", vs}, {"visit_openings", vo},
                      {"residence_ps", s.residence_ps}, {"path_length_angstrom", s.path_length_angstrom}});
    }
    j["molecules"] = mols;
    if (!used.skipped.empty() || !used.damage.empty()) {
      j["skipped_frames"] = used.skipped;
      j["damage"] = used.damage;
    }
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::printf("# %zu frames, ROI %s: %zu molecules, %zu paths, %zu entries, %zu exits, mean residence %.3f ps (%.3f s)\n", r.frames,
              o.roi.c_str(), r.molecule_count, r.path_count, r.entries, r.exits, r.mean_residence_ps, o.seconds);
  std::printf("# %zu openings (merge distance %.2f Å)", openings.openings.size(), o.openings.merge_distance);
  for (std::size_t k = 0; k < openings.openings.size(); ++k)
    if (openings.openings[k].in_count + openings.openings[k].out_count > 0)
      std::printf("; %zu: in %zu out %zu", k, openings.openings[k].in_count, openings.openings[k].out_count);
  std::printf("\n");
  if (o.run_clustering)
    std::printf("# %zu clusters, %zu edges from %zu segments (%zu weight-1 edges dropped), %.1f ms\n", clusters.clusters.size(),
                clusters.edges.size(), clusters.segment_count, clusters.dropped_edges, 1e3 * cluster_seconds);
  std::printf("# resid resname first_frame last_frame residence_ps path_length_A entry_opening exit_opening\n");
  for (std::size_t k = 0; k < visits.size(); ++k) {
    const auto& v = *visits[k].visit;
    std::printf("%d %s %zu %zu %.3f %.3f %u %u\n", visits[k].molecule->resid, visits[k].molecule->resname.c_str(),
                used.file_frame(v.first_frame), used.file_frame(v.last_frame), double(v.frames()) * r.frame_dt_ps, v.length_angstrom,
                openings.entry_opening[k], openings.exit_opening[k]);
  }
}

}  // namespace tessera::cli
