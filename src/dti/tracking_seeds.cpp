// Seed generation for track_streamlines: regions become lattices of voxel centres (plus a fixed
// jitter for several seeds per voxel) so the same spec always gives the same seeds.
#include <algorithm>
#include <cmath>
#include <string>

#include "tessera/dti/tensor_math.hpp"
#include "tessera/dti/tracking.hpp"

namespace tessera::dti {

namespace {

// SplitMix64: a fixed, platform independent jitter per (voxel, sample).
double unit_hash(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  x ^= x >> 31;
  return double(x >> 11) * (1.0 / 9007199254740992.0);
}

Eigen::Vector3d jitter(std::uint64_t cell, int sample, int per_voxel) {
  if (per_voxel <= 1) return Eigen::Vector3d::Zero();
  const std::uint64_t base = (cell * 64 + std::uint64_t(sample)) * 3;
  return Eigen::Vector3d(unit_hash(base), unit_hash(base + 1), unit_hash(base + 2)) - Eigen::Vector3d::Constant(0.5);
}

}  // namespace

Status make_seeds(const TensorVolume& volume, const SeedSpec& spec, int seeds_per_voxel,
                  std::vector<Eigen::Vector3d>& out) {
  out.clear();
  const VolumeGrid& g = volume.grid;
  const int per = std::max(1, seeds_per_voxel);
  auto add_voxel_seeds = [&](int i, int j, int k, std::uint64_t cell) {
    for (int s = 0; s < per; ++s) out.push_back(g.to_world(Eigen::Vector3d(i, j, k) + jitter(cell, s, per)));
  };
  switch (spec.kind) {
    case SeedSpec::Kind::points:
      out = spec.points;
      return Status::success();
    case SeedSpec::Kind::fa_threshold:
    case SeedSpec::Kind::mask: {
      std::vector<std::uint8_t> mask;
      if (spec.kind == SeedSpec::Kind::mask) {
        std::array<int, 3> dims{0, 0, 0};
        std::size_t size = spec.mask.size();
        if (spec.mask_volume) {
          mask.resize(spec.mask_volume->values.size());
          for (std::size_t v = 0; v < mask.size(); ++v) mask[v] = spec.mask_volume->values[v] > 0.5f;
          dims = spec.mask_volume->grid.dims;
          size = mask.size();
        } else {
          mask = spec.mask;
        }
        const bool dims_ok = !spec.mask_volume || dims == g.dims;
        if (size != g.voxel_count() || !dims_ok) {
          std::string m = "seed mask: ";
          if (spec.mask_volume) {
            m.append(std::to_string(dims[0])).append("x").append(std::to_string(dims[1])).append("x");
            m.append(std::to_string(dims[2])).append(" voxels");
          } else {
            m.append(std::to_string(size)).append(" voxels");
          }
          m.append(", the tensor volume has ").append(std::to_string(g.dims[0])).append("x");
          m.append(std::to_string(g.dims[1])).append("x").append(std::to_string(g.dims[2]));
          m.append(" = ").append(std::to_string(g.voxel_count()));
          return Status::error(StatusCode::invalid_input, std::move(m));
        }
      } else {
        mask.assign(g.voxel_count(), 0);
        for (std::size_t v = 0; v < mask.size(); ++v)
          mask[v] = volume.mask[v] && fractional_anisotropy(eigensystem(volume.tensors[v]).values) > spec.fa_threshold;
      }
      for (int k = 0; k < g.dims[2]; ++k)
        for (int j = 0; j < g.dims[1]; ++j)
          for (int i = 0; i < g.dims[0]; ++i)
            if (mask[g.index(i, j, k)]) add_voxel_seeds(i, j, k, g.index(i, j, k));
      return Status::success();
    }
    case SeedSpec::Kind::sphere:
    case SeedSpec::Kind::box: {
      Eigen::Vector3d lo, hi;
      if (spec.kind == SeedSpec::Kind::sphere) {
        lo = spec.centre - Eigen::Vector3d::Constant(spec.radius_mm);
        hi = spec.centre + Eigen::Vector3d::Constant(spec.radius_mm);
      } else {
        lo = spec.corner_a.cwiseMin(spec.corner_b);
        hi = spec.corner_a.cwiseMax(spec.corner_b);
      }
      // Index box of the region's bounding box; the lattice may extend past the grid (those
      // seeds are reported as outside).
      Eigen::Vector3d ilo = Eigen::Vector3d::Constant(1e300), ihi = Eigen::Vector3d::Constant(-1e300);
      for (int c = 0; c < 8; ++c) {
        const Eigen::Vector3d w((c & 1) ? hi.x() : lo.x(), (c & 2) ? hi.y() : lo.y(), (c & 4) ? hi.z() : lo.z());
        const Eigen::Vector3d v = g.to_voxel(w);
        ilo = ilo.cwiseMin(v);
        ihi = ihi.cwiseMax(v);
      }
      const Eigen::Vector3d cells = (ihi - ilo).array().floor() + 3;
      if (!(cells.prod() < 5e7)) return Status::error(StatusCode::invalid_input, "seed region spans more than 5e7 voxels");
      auto inside = [&](const Eigen::Vector3d& w) {
        if (spec.kind == SeedSpec::Kind::sphere) return (w - spec.centre).norm() <= spec.radius_mm;
        return (w.array() >= lo.array()).all() && (w.array() <= hi.array()).all();
      };
      const int i0 = int(std::floor(ilo.x())) - 1, j0 = int(std::floor(ilo.y())) - 1, k0 = int(std::floor(ilo.z())) - 1;
      const int i1 = int(std::ceil(ihi.x())) + 1, j1 = int(std::ceil(ihi.y())) + 1, k1 = int(std::ceil(ihi.z())) + 1;
      for (int k = k0; k <= k1; ++k)
        for (int j = j0; j <= j1; ++j)
          for (int i = i0; i <= i1; ++i) {
            const std::uint64_t cell = std::uint64_t(i - i0) + std::uint64_t(i1 - i0 + 1) *
                                                                   (std::uint64_t(j - j0) + std::uint64_t(j1 - j0 + 1) * std::uint64_t(k - k0));
            for (int s = 0; s < per; ++s) {
              const Eigen::Vector3d w = g.to_world(Eigen::Vector3d(i, j, k) + jitter(cell, s, per));
              if (inside(w)) out.push_back(w);
            }
          }
      return Status::success();
    }
  }
  return Status::success();
}

}  // namespace tessera::dti
