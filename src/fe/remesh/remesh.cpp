#include "tessera/fe/remesh/remesh.hpp"

#include <algorithm>
#include <chrono>

#include "tessera/fe/relax/relax.hpp"
#include "tessera/fe/remesh/quad_adjust.hpp"

namespace tessera::fe {

FeModel quad_mesh_model(const QuadMesh& mesh) {
  FeModel m;
  const int part = m.push_part({.id = 1, .name = "remesh"});
  for (std::size_t v = 0; v < mesh.nodes.size(); ++v) m.push_node(std::int64_t(v + 1), mesh.nodes[v]);
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
    m.push_shell(std::int64_t(f + 1), part, mesh.faces[f], mesh.faces[f][3] < 0 ? "CTRIA3" : "CQUAD4");
  m.finish_read(nullptr);
  return m;
}

RemeshResult remesh_part(const FeModel& model, std::span<const std::int32_t> shells_in, const VolumeParams& volume,
                         const RemeshParams& params, Progress& progress) {
  RemeshResult r;
  const auto t0 = std::chrono::steady_clock::now();
  r.status = capture_status([&]() -> Status {
    std::vector<std::int32_t> shells(shells_in.begin(), shells_in.end());
    if (shells.empty())
      for (std::size_t s = 0; s < model.shell_count(); ++s) shells.push_back(std::int32_t(s));
    if (shells.empty()) return Status::error(StatusCode::invalid_input, "remesh: the part has no shells");
    DistanceVolumeResult vol = build_distance_volume(model, shells, volume, progress);
    if (!vol.status.ok()) return vol.status;
    r.voxel_size = vol.volume.voxel_size();
    r.valid_voxels = vol.volume.valid_count();
    r.memory_bytes = vol.volume.memory_bytes();
    r.flipped_shells = vol.flipped_shells;
    DualMeshResult dual = extract_dual_mesh(vol.volume, progress);
    r.feature_nodes = dual.feature_nodes, r.corner_nodes = dual.corner_nodes, r.boundary_nodes = dual.boundary_nodes;
    r.rim_folds = dual.rim_folds, r.rim_flat_corners = dual.rim_flat_corners, r.rim_gaps_filled = dual.rim_gaps_filled;
    if (dual.mesh.faces.empty())
      return Status::error(StatusCode::invalid_input, "remesh: the volume gives no surface (a part thinner than or as small as a voxel of " +
                                                          std::to_string(r.voxel_size) + "?)");
    if (params.remove_rhombi) r.rhombi_removed = remove_rhombi(dual.mesh);
    if (params.pair_triangles) r.triangles_paired = pair_triangles(dual.mesh);
    if (params.relax) {
      const FeModel fresh = quad_mesh_model(dual.mesh);
      RelaxParams rp;
      rp.crease_angle = volume.feature_angle;
      const RelaxResult relaxed = relax(fresh, rp, progress);
      if (relaxed.status.code == StatusCode::cancelled) return relaxed.status;
      for (std::size_t i = 0; i < relaxed.nodes.size(); ++i) dual.mesh.nodes[std::size_t(relaxed.nodes[i])] = relaxed.positions[i];
    }
    r.mesh = std::move(dual.mesh);
    static_cast<RemeshFigures&>(r) = measure_remesh(r.mesh, model, shells, progress);
    return Status::success();
  });
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

AppliedRemesh apply_remesh(FeModel& model, std::span<const std::int32_t> shells, std::int32_t part, const RemeshResult& result) {
  AppliedRemesh out;
  out.removed.assign(shells.begin(), shells.end());
  std::vector<std::int32_t> index(result.mesh.nodes.size());
  for (std::size_t v = 0; v < index.size(); ++v) index[v] = model.add_node(result.mesh.nodes[v]), out.nodes.push_back(index[v]);
  model.remove_shells(out.removed);
  for (const auto& f : result.mesh.faces) {
    NewShell s;
    for (int k = 0; k < (f[3] < 0 ? 3 : 4); ++k) s.corners[std::size_t(k)] = index[std::size_t(f[std::size_t(k)])];
    s.part = part;
    out.shells.push_back(model.add_shell(s));
  }
  return out;
}

}  // namespace tessera::fe
