// build_distance_volume (thesis §2.2.2): the narrow band of 8^3 blocks within the cut-off of the
// part's triangles is found first (and refused when too large, before anything is allocated),
// then every voxel of those blocks asks the BVH for its closest point, re-measured in double, and
// classifies it as on a face, an edge or a vertex for the sign and the boundary test.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <numbers>
#include <optional>
#include <thread>
#include <tuple>

#include "fe/remesh/distance_volume_surface.hpp"
#include "tessera/core/parallel.hpp"
#include "tessera/core/triangle_bvh.hpp"
#include "tessera/fe/remesh/distance_volume.hpp"

namespace tessera::fe {

namespace {

constexpr int kB = DistanceVolume::kBlock;
constexpr int kBlockVoxels = kB * kB * kB;
// Per block as DistanceVolume::memory_bytes counts it: a float and a valid byte per voxel, plus
// the hash map's node.
constexpr double kBlockBytes = kBlockVoxels * (sizeof(float) + 1) + 32;
constexpr double kMiB = 1024.0 * 1024.0;
constexpr int kMaxDim = (1 << 20) * kB;  // DistanceVolume keys hold 21 bits of signed block coordinate

enum Region : int { face = 0, edge = 1, vertex = 2 };  // also the preference when distances tie

// Closest point of triangle abc to p and the feature it lies on: 0 the face, 1..3 vertex a, b, c,
// 4..6 edge ab, bc, ca. The same branches as closest_point_on_triangle (Ericson 5.1.5), telling
// which one answered.
struct TriangleFoot {
  glm::dvec3 point;
  int feature;
};

TriangleFoot closest_feature(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return {a, 1};
  const glm::dvec3 bp = p - b;
  const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return {b, 2};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return {a + ab * (d1 / (d1 - d3)), 4};
  const glm::dvec3 cp = p - c;
  const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return {c, 3};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return {a + ac * (d2 / (d2 - d6)), 6};
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return {b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6))), 5};
  const double denom = 1.0 / (va + vb + vc);
  return {a + ab * (vb * denom) + ac * (vc * denom), 0};
}

std::string format(const char* fmt, double a, double b = 0, double c = 0, double d = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, fmt, a, b, c, d);
  return buf;
}

struct Foot {
  glm::dvec3 point{0.0};
  double distance = 0;
  int region = face;
  std::uint32_t triangle = 0;
  glm::dvec3 normal{0.0};  // face normal, or the averaged normal of the edge or vertex
  bool on_boundary = false;
};

struct BlockOut {
  std::array<float, kBlockVoxels> d;
  std::array<std::uint8_t, kBlockVoxels> valid;
  int boundary_rejected = 0;
  int extended = 0;
};

class Builder {
 public:
  Builder(const FeModel& model, std::span<const std::int32_t> shells, const VolumeParams& params, Progress& progress,
          DistanceVolumeResult& r, std::span<const std::int32_t> feature_shells)
      : model_(model), shells_(shells), feature_shells_(feature_shells), p_(params), progress_(progress), r_(r) {}

  void run() {
    check_params();
    progress_.set_stage("volume: orienting the part");
    ps_ = volume_detail::prepare_surface(model_, shells_);
    r_.shells = int(ps_.surface_shells.size());
    r_.flipped_shells = ps_.flipped;
    progress_.report(0.02);
    progress_.check();
    make_grid();
    progress_.set_stage("volume: narrow band");
    const std::vector<glm::ivec3> blocks = band_blocks();
    progress_.report(0.1);
    progress_.set_stage("volume: distances");
    fill(blocks);
    progress_.set_stage("volume: feature lines");
    r_.volume.boundary_segments = std::move(ps_.boundary_segments);
    volume_detail::mark_features(model_, ps_.shells, feature_shells_, p_, r_.volume);
    progress_.report(1.0);
  }

 private:
  void check_params() const {
    const auto bad = [](const char* what) { throw Error(StatusCode::invalid_input, std::string("volume: ") + what); };
    if (p_.voxel_size && !(*p_.voxel_size > 0 && std::isfinite(*p_.voxel_size))) bad("voxel_size must be positive");
    if (!(p_.cutoff > 0 && std::isfinite(p_.cutoff))) bad("cutoff must be positive");
    if (!(p_.boundary_angle >= 0 && p_.boundary_angle <= 90)) bad("boundary_angle must lie in [0, 90] degrees");
    if (!(p_.rim_extension >= 0 && p_.rim_extension <= 4)) bad("rim_extension must lie in [0, 4] voxels");
    if (!(p_.feature_angle > 0 && p_.feature_angle < 180)) bad("feature_angle must lie in (0, 180) degrees");
    if (!(p_.max_megabytes > 0)) bad("max_megabytes must be positive");
  }

  void make_grid() {
    const glm::dvec3 size = ps_.hi - ps_.lo;
    const double extent = std::max({size.x, size.y, size.z});
    double h = 0;
    if (p_.voxel_size) h = *p_.voxel_size;
    else if (p_.size_from == VoxelSizeFrom::median_edge && ps_.median_edge > 0) h = ps_.median_edge;
    else  // the thesis's shortest edge, so no small feature is missed; but one sliver edge (nodes
          // nearly coincident) must not blow the grid up: 2048 voxels across the part is finer
          // than any remesh of it needs.
      h = std::max(ps_.shortest_edge, extent / 2048);
    cutoff_ = p_.cutoff * h * std::numbers::sqrt3;
    tol_ = 1e-6 * extent + 1e-9 * h;  // covers the BVH's float ranking
    cos_boundary_ = std::cos(p_.boundary_angle * std::numbers::pi / 180);
    extension_ = p_.rim_extension > 0 ? p_.rim_extension * h : -1.0;

    // Blocks of edge b that a plane slab of thickness 2 cutoff meets, on average over its
    // placement: an estimate only (close sheets share blocks, an axis-aligned plate may fit one
    // layer), so only a volume far beyond the limit is refused on it; the band is counted next.
    const double b = kB * h;
    const double estimate_bytes = ps_.area * (2 * cutoff_ + b) / (b * b * b) * kBlockBytes;
    // (StatusCode has no code for "too large": the parameters ask for more than allowed.)
    if (estimate_bytes > 2 * p_.max_megabytes * kMiB)
      throw Error(StatusCode::invalid_input,
                  format("volume: voxel size %g would need about %.1f MiB for the narrow band (estimated from the surface area "
                         "%g), more than max_megabytes = %g MiB",
                         h, estimate_bytes / kMiB, ps_.area, p_.max_megabytes));
    const double pad = cutoff_ + h;
    // A shifted grid starts up to a voxel earlier, so it takes one voxel more to reach the far side.
    const glm::dvec3 shift = glm::clamp(p_.grid_shift, 0.0, 1.0);
    const bool shifted = shift != glm::dvec3(0.0);
    const glm::dvec3 dims = glm::ceil((size + 2 * pad) / h) + (shifted ? 2.0 : 1.0);
    if (std::max({dims.x, dims.y, dims.z}) > kMaxDim)
      throw Error(StatusCode::invalid_input, format("volume: voxel size %g gives more than %g voxels along an axis", h, kMaxDim));
    r_.volume = DistanceVolume(ps_.lo - pad - shift * h, h, glm::ivec3(dims));
  }

  // Every block with a voxel within the cut-off of some triangle: per triangle, its grown bounding
  // box in blocks is halved until a box is too far from the triangle or one block.
  std::vector<glm::ivec3> band_blocks() {
    const DistanceVolume& vol = r_.volume;
    const glm::ivec3 nb = (vol.dims() + (kB - 1)) / kB;
    const double h = vol.voxel_size();
    const std::size_t tris = ps_.triangle_normals.size();
    const auto linear = [&](const glm::ivec3& c) {
      return (std::uint64_t(c.z) * std::uint64_t(nb.y) + std::uint64_t(c.y)) * std::uint64_t(nb.x) + std::uint64_t(c.x);
    };
    const auto compact = [](std::vector<std::uint64_t>& v) {
      std::sort(v.begin(), v.end());
      v.erase(std::unique(v.begin(), v.end()), v.end());
    };
    const double max_blocks = p_.max_megabytes * kMiB / kBlockBytes;
    std::vector<std::uint64_t> all;
    std::mutex all_mutex;
    std::atomic<std::size_t> done{0};
    std::atomic<bool> too_large{false};
    double extrapolated = 0;  // blocks, from a chunk that passed the limit on its own (under all_mutex)
    parallel_chunks(tris, 256, [&](std::size_t begin, std::size_t end) {
      std::vector<std::uint64_t> keys;
      std::size_t kept = 0;
      for (std::size_t t = begin; t < end && !progress_.cancelled() && !too_large; ++t) {
        const std::uint32_t* v = &ps_.triangles[3 * t];
        const glm::dvec3 a = model_.node_position(v[0]), b = model_.node_position(v[1]), c = model_.node_position(v[2]);
        const glm::dvec3 lo = glm::min(a, glm::min(b, c)) - cutoff_, hi = glm::max(a, glm::max(b, c)) + cutoff_;
        const glm::ivec3 blo = glm::clamp(glm::ivec3(glm::floor((lo - vol.origin()) / (h * kB))), glm::ivec3(0), nb - 1);
        const glm::ivec3 bhi = glm::clamp(glm::ivec3(glm::floor((hi - vol.origin()) / (h * kB))), glm::ivec3(0), nb - 1);
        const auto descend = [&](const auto& self, glm::ivec3 l, glm::ivec3 u) -> void {
          const glm::dvec3 pmin = vol.position(l * kB), pmax = vol.position(u * kB + (kB - 1));
          const glm::dvec3 centre = 0.5 * (pmin + pmax);
          const double reach = cutoff_ + 0.5 * glm::length(pmax - pmin) + tol_;
          if (glm::length(closest_point_on_triangle(centre, a, b, c) - centre) > reach) return;
          const glm::ivec3 span = u - l;
          if (span == glm::ivec3(0)) {
            keys.push_back(linear(l));
            return;
          }
          const int axis = span.x >= span.y && span.x >= span.z ? 0 : span.y >= span.z ? 1 : 2;
          glm::ivec3 u1 = u, l2 = l;
          u1[axis] = l[axis] + span[axis] / 2;
          l2[axis] = u1[axis] + 1;
          self(self, l, u1);
          self(self, l2, u);
        };
        descend(descend, blo, bhi);
        if (keys.size() > (1u << 20) && keys.size() > 2 * kept) {  // neighbours share blocks: drop repeats as we go
          compact(keys);
          kept = keys.size();
          if (double(kept) > max_blocks) {  // a part of the band is too large already: stop counting
            const std::lock_guard lock(all_mutex);
            extrapolated = std::max(extrapolated, double(kept) * double(end - begin) / double(t + 1 - begin));
            too_large = true;
          }
        }
      }
      compact(keys);
      {
        const std::lock_guard lock(all_mutex);
        if (!too_large) all.insert(all.end(), keys.begin(), keys.end());
      }
      progress_.report(0.02 + 0.08 * double(done += end - begin) / double(tris));
    });
    progress_.check();
    compact(all);  // sorted: the same blocks in the same order whatever the threads did
    const double bytes = (too_large ? extrapolated : double(all.size())) * kBlockBytes;
    if (too_large || bytes > p_.max_megabytes * kMiB)
      throw Error(StatusCode::invalid_input,
                  format(too_large ? "volume: voxel size %g would need about %.1f MiB for the narrow band (%.0f blocks, extrapolated "
                                     "from part of it), more than max_megabytes = %g MiB"
                                   : "volume: voxel size %g would need %.1f MiB for the narrow band (%.0f blocks), more than "
                                     "max_megabytes = %g MiB",
                         h, bytes / kMiB, bytes / kBlockBytes, p_.max_megabytes));
    std::vector<glm::ivec3> blocks(all.size());
    for (std::size_t i = 0; i < all.size(); ++i) {
      const std::uint64_t k = all[i];
      blocks[i] = kB * glm::ivec3(int(k % std::uint64_t(nb.x)), int(k / std::uint64_t(nb.x) % std::uint64_t(nb.y)),
                                  int(k / (std::uint64_t(nb.x) * std::uint64_t(nb.y))));
    }
    return blocks;
  }

  // Voxels of the band in batches: the blocks of a batch in parallel (each its own hint, so
  // nothing depends on which thread ran it), then stored in block order.
  void fill(const std::vector<glm::ivec3>& blocks) {
    std::vector<glm::dvec3> positions;  // the part's nodes only: the BVH's float precision is relative to their extent
    std::vector<std::uint32_t> compact(model_.node_count(), ~0u), tris(ps_.triangles.size());
    for (std::size_t i = 0; i < tris.size(); ++i) {
      auto& c = compact[ps_.triangles[i]];
      if (c == ~0u) {
        c = std::uint32_t(positions.size());
        positions.push_back(model_.node_position(ps_.triangles[i]));
      }
      tris[i] = c;
    }
    bvh_.emplace(positions, tris);
    for (const auto& b : blocks) r_.volume.touch_block(b);
    const std::size_t threads = std::clamp<std::size_t>(std::thread::hardware_concurrency(), 1, 16);
    const std::size_t batch = 64 * threads;
    std::vector<BlockOut> out(std::min(batch, blocks.size()));
    for (std::size_t b0 = 0; b0 < blocks.size(); b0 += batch) {
      const std::size_t n = std::min(batch, blocks.size() - b0);
      std::atomic<std::size_t> next{0};
      parallel_chunks(threads, 1, [&](std::size_t, std::size_t) {
        std::vector<std::uint32_t> near;
        for (std::size_t k; !progress_.cancelled() && (k = next++) < n;) fill_block(blocks[b0 + k], out[k], near);
      });
      progress_.check();
      for (std::size_t k = 0; k < n; ++k) {
        const glm::ivec3 b = blocks[b0 + k];
        for (int i = 0; i < kBlockVoxels; ++i)
          if (out[k].valid[i]) r_.volume.set(b + glm::ivec3(i % kB, i / kB % kB, i / (kB * kB)), out[k].d[i], out[k].valid[i] == 2);
        r_.invalid_boundary += out[k].boundary_rejected;
        r_.extended += out[k].extended;
      }
      progress_.report(0.1 + 0.85 * double(b0 + n) / double(blocks.size()));
    }
  }

  void fill_block(const glm::ivec3& b, BlockOut& out, std::vector<std::uint32_t>& near) const {
    out.valid.fill(0);
    out.boundary_rejected = 0;
    out.extended = 0;
    std::optional<glm::dvec3> hint;
    for (int i = 0; i < kBlockVoxels; ++i) {
      const glm::ivec3 v = b + glm::ivec3(i % kB, i / kB % kB, i / (kB * kB));
      if (!r_.volume.inside(v)) continue;
      const glm::dvec3 p = r_.volume.position(v);
      const std::optional<Foot> f = closest(p, hint, near);
      if (!f || f->distance > cutoff_) continue;
      const glm::dvec3 dv = p - f->point;
      const double along = glm::dot(dv, f->normal);
      // Thesis: nearest to the boundary, a voxel is beyond the rim when its distance vector
      // leaves the normal (either side) by more than boundary_angle: there the distance would
      // carry the surface on past the boundary. Within rim_extension of the rim the surface runs
      // on in its tangent plane instead (the dual mesh is trimmed on the rim); farther, invalid.
      if (f->on_boundary && f->distance > 1e-9 * r_.volume.voxel_size() && std::abs(along) < cos_boundary_ * f->distance) {
        const double past = glm::length(dv - along * f->normal);
        if (past > extension_) {
          ++out.boundary_rejected;
          continue;
        }
        ++out.extended;
        out.valid[i] = 2;
        out.d[i] = float(along);
        continue;
      }
      out.valid[i] = 1;
      out.d[i] = float(along < 0 ? -f->distance : f->distance);
    }
  }

  Foot foot(const glm::dvec3& p, std::uint32_t t) const {
    const std::uint32_t* v = &ps_.triangles[3 * std::size_t(t)];
    const TriangleFoot tf = closest_feature(p, model_.node_position(v[0]), model_.node_position(v[1]), model_.node_position(v[2]));
    Foot f{tf.point, glm::length(p - tf.point), face, t, ps_.triangle_normals[t], false};
    if (tf.feature >= 1 && tf.feature <= 3) {
      const std::uint32_t n = v[tf.feature - 1];
      f.region = vertex;
      f.normal = ps_.vertex_normals[n];
      f.on_boundary = ps_.vertex_on_boundary[n] != 0;
    } else if (tf.feature >= 4) {
      const std::int32_t e = ps_.triangle_edges[t][tf.feature - 4];
      f.region = edge;
      f.normal = ps_.edge_normals[e];
      f.on_boundary = ps_.edge_on_boundary[e] != 0;
    }
    return f;
  }

  // Nearest point of the part within the cut-off. A foot on an edge or a vertex is checked
  // against every triangle as near (the BVH ranks in float): at the same distance (within the
  // float tolerance) the inside of the surface wins over its boundary, a face over an edge over a
  // vertex (thesis: the element is favoured), then the nearer, then the lower triangle.
  std::optional<Foot> closest(const glm::dvec3& p, std::optional<glm::dvec3>& hint, std::vector<std::uint32_t>& near) const {
    const double full = cutoff_ + tol_;
    const double radius = hint ? std::min(full, glm::length(p - *hint) + tol_) : full;
    std::optional<ClosestPoint> hit = bvh_->closest_point(p, radius);
    if (!hit && radius < full) hit = bvh_->closest_point(p, full);
    if (!hit) return std::nullopt;
    Foot best = foot(p, hit->triangle);
    if (best.region != face) {
      bvh_->triangles_near(p, best.distance + 2 * tol_, near);
      for (const std::uint32_t t : near) {
        if (t == best.triangle) continue;
        const Foot f = foot(p, t);
        const bool better = f.distance < best.distance - tol_ ||
                            (f.distance <= best.distance + tol_ &&
                             std::make_tuple(f.on_boundary, f.region, f.distance, f.triangle) <
                                 std::make_tuple(best.on_boundary, best.region, best.distance, best.triangle));
        if (better) best = f;
      }
    }
    hint = best.point;
    return best;
  }

  const FeModel& model_;
  std::span<const std::int32_t> shells_, feature_shells_;
  const VolumeParams& p_;
  Progress& progress_;
  DistanceVolumeResult& r_;
  volume_detail::PartSurface ps_;
  std::optional<TriangleBvh> bvh_;
  double cutoff_ = 0, tol_ = 0, cos_boundary_ = 0, extension_ = -1;
};

}  // namespace

DistanceVolumeResult build_distance_volume(const FeModel& model, std::span<const std::int32_t> shells, const VolumeParams& params,
                                           Progress& progress, std::span<const std::int32_t> feature_shells) {
  const auto start = std::chrono::steady_clock::now();
  DistanceVolumeResult r;
  r.status = capture_status([&] { Builder(model, shells, params, progress, r, feature_shells).run(); });
  if (!r.status.ok()) r.volume = DistanceVolume();
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace tessera::fe
