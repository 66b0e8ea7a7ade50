#include "tessera/dti/tracking.hpp"

#include <Eigen/Dense>
#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

#ifdef __linux__
#include <sys/mman.h>
#endif

#include "tessera/core/parallel.hpp"
#include "tessera/core/rkf45.hpp"
#include "tessera/dti/fast_tensor.hpp"
#include "tessera/dti/tensor_math.hpp"

namespace tessera::dti {

const char* to_string(StopReason reason) {
  switch (reason) {
    case StopReason::none: return "none";
    case StopReason::fa: return "fa";
    case StopReason::angle: return "angle";
    case StopReason::mask: return "mask";
    case StopReason::outside: return "outside";
    case StopReason::length: return "length";
    case StopReason::no_direction: return "no_direction";
  }
  return "?";
}

TrackingParams dipy_compatible_params(double step_mm, double fa_threshold, double max_angle_deg) {
  TrackingParams p;
  p.step_mm = step_mm;
  p.integrator = Integrator::euler;
  p.interpolation = TensorInterpolation::nearest;  // only the initial direction (nearest voxel's e1)
  p.direction = DirectionMode::eudx_vector;
  p.fa_stop = FaStopMode::trilinear_fa_map;
  p.fa_threshold = fa_threshold;
  p.max_angle_deg = max_angle_deg;
  p.max_length_mm = 500 * step_mm;  // LocalTracking maxlen = 500 points per half
  p.keep_stopping_point = true;
  return p;
}

namespace {

struct Probe {
  bool ok = false;          // direction found
  StopReason why = StopReason::none;  // when not ok
  Eigen::Vector3d dir{0, 0, 0};
  double fa = 0;            // FA at the point (for the stop test)
};

/// The 8 corner tensors of the trilinear cell last sampled, as doubles, with their mask: a
/// track takes 4 or 5 probes per voxel it crosses (RK4 at 0.5 voxel steps), and most of them
/// stay in the same cell. One per half track; results do not depend on it, only the speed.
struct CellCache {
  int i0 = -1, j0 = -1, k0 = -1;  // -1: empty (the interior path needs i0 >= 0)
  double t[8][6];
  double dx[4][6];    // t[c + 1] - t[c] for the x edges c = 0, 2, 4, 6
  bool in[8];
  bool all_in = false;  // every corner masked in: nested lerps instead of the renormalised sum
  double lambda = 0;  // principal_direction's warm start (0: none)
};

/// floor for values above INT_MIN, without the libm call (no SSE4.1 round here).
inline int floor_int(double x) {
  const int i = int(x);
  return i - (x < double(i));
}

/// Shared, read-only state of one tracking run; every method is safe to call concurrently.
class Tracker {
 public:
  Tracker(const TensorVolume& volume, const TrackingParams& params)
      : volume_(volume), params_(params), field_(volume, params.interpolation) {
    cos_max_ = std::cos(params.max_angle_deg * M_PI / 180.0);
    fast_trilinear_ = params.interpolation == TensorInterpolation::trilinear;
    for (int a = 0; a < 3; ++a) box_[a] = volume.grid.dims[a] - 0.5;
    // Per-voxel FA and e1 only where a mode reads them (EuDX, FA map): the default mode works on
    // the sampled tensor alone, and on a 128^3 volume this pass costs as much as 10,000 tracks.
    if (params.direction != DirectionMode::eudx_vector && params.fa_stop != FaStopMode::trilinear_fa_map) return;
    const std::size_t n = volume.grid.voxel_count();
    fa_.assign(n, 0.0f);
    e1_.assign(n, Eigen::Vector3d::Zero());
    parallel_chunks(n, 4096, params.threads, [&](std::size_t begin, std::size_t end) {
      for (std::size_t v = begin; v < end; ++v) {
        if (!volume.mask[v]) continue;
        const Eigensystem e = eigensystem(volume.tensors[v]);
        fa_[v] = float(fractional_anisotropy(e.values));
        e1_[v] = e.vectors.col(0);
      }
    });
  }

  const TensorField& field() const { return field_; }

  /// Starts loading the 8 corners (tensors and mask) of the cell at world point x: a track
  /// enters a new cell about every other step, and the corners of a random seed's cells are
  /// rarely in cache. Only a hint: no effect on the result.
  void prefetch_cell(const Eigen::Vector3d& x) const {
    if (!fast_trilinear_) return;
    const Eigen::Vector3d ijk = field_.to_voxel(x);
    if (!in_box(ijk)) return;
    const std::array<int, 3>& dims = volume_.grid.dims;
    const int i0 = floor_int(ijk.x()), j0 = floor_int(ijk.y()), k0 = floor_int(ijk.z());
    if (i0 < 0 || j0 < 0 || k0 < 0 || i0 + 1 >= dims[0] || j0 + 1 >= dims[1] || k0 + 1 >= dims[2]) return;
    const std::size_t base = volume_.grid.index(i0, j0, k0), sy = std::size_t(dims[0]), sz = sy * std::size_t(dims[1]);
    for (std::size_t off : {std::size_t(0), sy, sz, sy + sz}) {
      __builtin_prefetch(&volume_.tensors[base + off]);
      __builtin_prefetch(&volume_.tensors[base + off + 1].zz);
      __builtin_prefetch(&volume_.mask[base + off]);
    }
  }

  /// VolumeGrid::contains_voxel, inline: [-0.5, dims - 0.5] per axis.
  bool in_box(const Eigen::Vector3d& ijk) const {
    return ijk.x() >= -0.5 && ijk.x() <= box_[0] && ijk.y() >= -0.5 && ijk.y() <= box_[1] && ijk.z() >= -0.5 &&
           ijk.z() <= box_[2];
  }

  /// Trilinear tensor at `ijk` (inside the grid box) through the cell cache: 1 sampled, 0 the
  /// nearest voxel is masked out, -1 not an interior cell (the caller takes TensorField's path).
  /// The same trilinear mean as TensorField::sample_voxel (to rounding where all 8 corners are
  /// in, the same sums in the same order where the mask drops some).
  int sample_cached(const Eigen::Vector3d& ijk, CellCache& cache, Sym6& out) const {
    const std::array<int, 3>& dims = volume_.grid.dims;
    const int i0 = floor_int(ijk.x()), j0 = floor_int(ijk.y()), k0 = floor_int(ijk.z());
    if (i0 < 0 || j0 < 0 || k0 < 0 || i0 + 1 >= dims[0] || j0 + 1 >= dims[1] || k0 + 1 >= dims[2]) return -1;
    if (i0 != cache.i0 || j0 != cache.j0 || k0 != cache.k0) {
      const std::size_t base = volume_.grid.index(i0, j0, k0), sy = std::size_t(dims[0]), sz = sy * std::size_t(dims[1]);
      for (int c = 0; c < 8; ++c) {
        const std::size_t v = base + std::size_t(c & 1) + ((c >> 1) & 1) * sy + ((c >> 2) & 1) * sz;
        const Tensor6& t = volume_.tensors[v];
        cache.in[c] = volume_.mask[v] != 0;
        cache.t[c][0] = t.xx, cache.t[c][1] = t.xy, cache.t[c][2] = t.xz;
        cache.t[c][3] = t.yy, cache.t[c][4] = t.yz, cache.t[c][5] = t.zz;
      }
      cache.all_in = true;
      for (int c = 0; c < 8; ++c) cache.all_in = cache.all_in && cache.in[c];
      for (int e = 0; e < 4; ++e)
        for (int q = 0; q < 6; ++q) cache.dx[e][q] = cache.t[2 * e + 1][q] - cache.t[2 * e][q];
      cache.i0 = i0, cache.j0 = j0, cache.k0 = k0;
    }
    // Nearest voxel, as TensorField::masked_in rounds (floor(x + 0.5)); one of the 8 corners here.
    const int ni = floor_int(ijk.x() + 0.5) - i0, nj = floor_int(ijk.y() + 0.5) - j0, nk = floor_int(ijk.z() + 0.5) - k0;
    if (!cache.in[ni | (nj << 1) | (nk << 2)]) return 0;
    const double fx = ijk.x() - i0, fy = ijk.y() - j0, fz = ijk.z() - k0;
    if (cache.all_in) {
      // The same trilinear mean (the weights sum to 1), as x, then y, then z lerps: a shorter
      // dependency chain than 8 accumulations and a division, which bounds a track's speed.
      for (int q = 0; q < 6; ++q) {
        const double e0 = cache.t[0][q] + fx * cache.dx[0][q], e1 = cache.t[2][q] + fx * cache.dx[1][q];
        const double e2 = cache.t[4][q] + fx * cache.dx[2][q], e3 = cache.t[6][q] + fx * cache.dx[3][q];
        const double f0 = e0 + fy * (e1 - e0), f1 = e2 + fy * (e3 - e2);
        out[q] = f0 + fz * (f1 - f0);
      }
      return 1;
    }
    const double wx[2] = {1 - fx, fx}, wy[2] = {1 - fy, fy}, wz[2] = {1 - fz, fz};
    double sum[6] = {0, 0, 0, 0, 0, 0};
    double total = 0;
    for (int c = 0; c < 8; ++c) {
      if (!cache.in[c]) continue;
      const double w = wx[c & 1] * wy[(c >> 1) & 1] * wz[(c >> 2) & 1];
      const double* t = cache.t[c];
      sum[0] += w * t[0], sum[1] += w * t[1], sum[2] += w * t[2], sum[3] += w * t[3], sum[4] += w * t[4], sum[5] += w * t[5];
      total += w;
    }
    if (!(total > 0)) return 0;
    const double s = 1.0 / total;
    out = {sum[0] * s, sum[1] * s, sum[2] * s, sum[3] * s, sum[4] * s, sum[5] * s};
    return 1;
  }

  /// Direction (sign agreeing with `prev`, none when prev is zero) and FA at world point x.
  /// `with_fa` false skips FA (inner RK4 / RKF45 stages, which only need the direction).
  /// `cache` (may be null) keeps the last trilinear cell's corners between calls.
  Probe probe(const Eigen::Vector3d& x, const Eigen::Vector3d& prev, bool with_fa = true,
              CellCache* cache = nullptr) const {
    Probe p;
    const Eigen::Vector3d ijk = snapped(field_.to_voxel(x));
    if (!in_box(ijk)) return fail(p, StopReason::outside);
    if (params_.direction == DirectionMode::tensor_e1) {
      Sym6 t;
      const int fast = cache && fast_trilinear_ ? sample_cached(ijk, *cache, t) : -1;
      if (fast == 0) return fail(p, StopReason::mask);
      if (fast < 0) {
        if (!field_.masked_in(ijk)) return fail(p, StopReason::mask);
        Eigen::Matrix3d m;
        if (!field_.sample_voxel(ijk, m)) return fail(p, StopReason::mask);
        t = to_sym6(m);
      }
      p.dir = principal_direction_fast(t, cache ? &cache->lambda : nullptr);
      if (with_fa) p.fa = params_.fa_stop == FaStopMode::trilinear_fa_map ? fa_trilinear(ijk) : fa_fast(t);
    } else {
      if (!field_.masked_in(ijk)) return fail(p, StopReason::mask);
      p.fa = params_.fa_stop == FaStopMode::trilinear_fa_map ? fa_trilinear(ijk) : fa_nearest(ijk);
      if (prev.squaredNorm() == 0) {
        p.dir = e1_[nearest(ijk)];
      } else if (!eudx_direction(ijk, prev, p.dir, p.why)) {
        p.ok = false;
        return p;
      }
    }
    if (!p.dir.allFinite() || !std::isfinite(p.fa)) return fail(p, StopReason::no_direction);
    if (prev.dot(p.dir) < 0) p.dir = -p.dir;
    p.ok = true;
    return p;
  }

  /// One half track from `seed` along `dir0`; points exclude the seed.
  StopReason half(const Eigen::Vector3d& seed, const Eigen::Vector3d& dir0, std::vector<Eigen::Vector3f>& points) const {
    if (params_.integrator == Integrator::rkf45) return half_rkf45(seed, dir0, points);
    const double h = params_.step_mm;
    Eigen::Vector3d x = seed, dir = dir0;
    double length = 0;
    CellCache cache;
    // The direction at the seed takes the sign of dir0 (dipy: the getter starts from the initial direction).
    Probe here = probe(x, dir, true, &cache);
    while (true) {
      if (!here.ok) return here.why;
      if (length + h > params_.max_length_mm * (1 + 1e-12)) return StopReason::length;
      Eigen::Vector3d d = here.dir;
      prefetch_cell(x + (2 * h) * here.dir);
      if (params_.integrator == Integrator::rk4) {
        const Probe k2 = probe(x + 0.5 * h * here.dir, here.dir, false, &cache);
        if (!k2.ok) return k2.why;
        const Probe k3 = probe(x + 0.5 * h * k2.dir, k2.dir, false, &cache);
        if (!k3.ok) return k3.why;
        const Probe k4 = probe(x + h * k3.dir, k3.dir, false, &cache);
        if (!k4.ok) return k4.why;
        d = (here.dir + 2 * k2.dir + 2 * k3.dir + k4.dir) * (1.0 / 6.0);
      }
      const double dn = d.norm();
      if (!(dn > 0)) return StopReason::no_direction;
      if (params_.direction == DirectionMode::tensor_e1 && d.dot(dir) < cos_max_ * dn * dir.norm()) return StopReason::angle;
      const Eigen::Vector3d next = x + h * d;
      dir = d * (1.0 / dn);
      const StopReason stop = stop_at(next, dir, here, &cache);
      if (stop != StopReason::none) {
        if (params_.keep_stopping_point) points.push_back(next.cast<float>());
        return stop;
      }
      x = next;
      length += h;
      points.push_back(x.cast<float>());
    }
  }

 private:
  static Probe fail(Probe& p, StopReason why) {
    p.ok = false;
    p.why = why;
    return p;
  }

  /// Stop test at a new point: outside, mask, FA. Leaves the probe there in `here`; a probe that
  /// only lacks a direction (eudx) does not stop here but at the next step, as in dipy.
  StopReason stop_at(const Eigen::Vector3d& x, const Eigen::Vector3d& dir, Probe& here, CellCache* cache = nullptr) const {
    here = probe(x, dir, true, cache);
    if (!here.ok && (here.why == StopReason::outside || here.why == StopReason::mask)) return here.why;
    if (here.ok || params_.direction == DirectionMode::eudx_vector) {
      const double fa = here.ok ? here.fa : fa_for_stop(x);
      if (!(fa > params_.fa_threshold)) return StopReason::fa;
    }
    return StopReason::none;
  }

  // Seeds sit on voxel centres; the world-to-voxel round trip leaves them 1e-15 either side of
  // the integer, which flips floor() at the grid's faces. Snapping makes the side deterministic:
  // the integer itself.
  static Eigen::Vector3d snapped(Eigen::Vector3d ijk) {
    for (int a = 0; a < 3; ++a) {
      const double r = std::abs(ijk[a]) < 1e9 ? double(floor_int(ijk[a] + 0.5)) : std::floor(ijk[a] + 0.5);
      if (std::abs(ijk[a] - r) < 1e-10) ijk[a] = r;
    }
    return ijk;
  }

  double fa_for_stop(const Eigen::Vector3d& x) const {
    const Eigen::Vector3d ijk = snapped(field_.to_voxel(x));
    return params_.fa_stop == FaStopMode::trilinear_fa_map ? fa_trilinear(ijk) : fa_nearest(ijk);
  }

  std::size_t nearest(const Eigen::Vector3d& ijk) const {
    const VolumeGrid& g = volume_.grid;
    return g.index(std::clamp(int(std::lround(ijk.x())), 0, g.dims[0] - 1),
                   std::clamp(int(std::lround(ijk.y())), 0, g.dims[1] - 1),
                   std::clamp(int(std::lround(ijk.z())), 0, g.dims[2] - 1));
  }
  double fa_nearest(const Eigen::Vector3d& ijk) const { return fa_[nearest(ijk)]; }

  // dipy's trilinear interpolation: inside [-0.5, dims - 0.5), edge voxels repeated.
  double fa_trilinear(const Eigen::Vector3d& p) const {
    const VolumeGrid& g = volume_.grid;
    int idx[3][2];
    double w[3][2];
    for (int a = 0; a < 3; ++a) {
      if (p[a] < -0.5 || p[a] >= g.dims[a] - 0.5) return 0.0;
      const double f = std::floor(p[a]);
      const int fi = int(f);
      idx[a][0] = fi + (fi == -1);
      idx[a][1] = fi + (fi != g.dims[a] - 1);
      w[a][0] = 1 - (p[a] - f);
      w[a][1] = p[a] - f;
    }
    double s = 0;
    for (int c = 0; c < 8; ++c)
      s += w[0][c & 1] * w[1][(c >> 1) & 1] * w[2][(c >> 2) & 1] * fa_[g.index(idx[0][c & 1], idx[1][(c >> 1) & 1], idx[2][(c >> 2) & 1])];
    return s;
  }

  // dipy propspeed _propagation_direction with one peak per voxel (e1, qa 1 where masked in).
  bool eudx_direction(const Eigen::Vector3d& p, const Eigen::Vector3d& prev, Eigen::Vector3d& dir, StopReason& why) const {
    const VolumeGrid& g = volume_.grid;
    const int i0 = int(std::floor(p.x())), j0 = int(std::floor(p.y())), k0 = int(std::floor(p.z()));
    if (i0 < 0 || j0 < 0 || k0 < 0 || i0 + 1 >= g.dims[0] || j0 + 1 >= g.dims[1] || k0 + 1 >= g.dims[2]) {
      why = StopReason::outside;
      return false;
    }
    const double fx = p.x() - i0, fy = p.y() - j0, fz = p.z() - k0;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double total = 0;
    bool angle_dropped = false;
    for (int c = 0; c < 8; ++c) {
      const std::size_t v = g.index(i0 + (c & 1), j0 + ((c >> 1) & 1), k0 + ((c >> 2) & 1));
      if (!volume_.mask[v]) continue;
      Eigen::Vector3d e = e1_[v];
      const double dot = prev.dot(e);
      if (std::abs(dot) < cos_max_) {
        angle_dropped = true;
        continue;
      }
      if (dot < 0) e = -e;
      const double w = ((c & 1) ? fx : 1 - fx) * (((c >> 1) & 1) ? fy : 1 - fy) * (((c >> 2) & 1) ? fz : 1 - fz);
      sum += w * e;
      total += w;
    }
    if (total < 0.5 || !(sum.squaredNorm() > 0)) {
      why = angle_dropped ? StopReason::angle : StopReason::mask;
      return false;
    }
    dir = sum.normalized();
    return true;
  }

  StopReason half_rkf45(const Eigen::Vector3d& seed, const Eigen::Vector3d& dir0, std::vector<Eigen::Vector3f>& points) const {
    Eigen::Vector3d last_dir = dir0, last_x = seed;
    StopReason stop = StopReason::none;
    CellCache cache;
    Probe here = probe(seed, dir0, true, &cache);
    if (!here.ok) return here.why;
    last_dir = here.dir;
    const Rkf45Rhs rhs = [&](double, const Eigen::VectorXd& y, Eigen::VectorXd& dydt) {
      const Probe p = probe(y, last_dir, false, &cache);
      dydt = p.ok ? p.dir : last_dir;  // off the field: keep going straight, the step is tested after
    };
    const Rkf45AfterStep after = [&](double, Eigen::VectorXd& y, double h) {
      const Eigen::Vector3d x = y;
      const Eigen::Vector3d chord = (x - last_x) / std::max(h, 1e-300);
      if (chord.dot(last_dir) < cos_max_ * chord.norm()) {
        stop = StopReason::angle;
        return false;
      }
      stop = stop_at(x, chord.normalized(), here, &cache);
      if (stop == StopReason::none && !here.ok) stop = here.why;
      if (stop != StopReason::none) {
        if (params_.keep_stopping_point) points.push_back(x.cast<float>());
        return false;
      }
      points.push_back(x.cast<float>());
      last_x = x;
      last_dir = here.dir;
      return true;
    };
    Rkf45Params rp;
    rp.tolerance = params_.rkf45_tolerance_mm;
    rp.initial_step = params_.step_mm;
    rp.max_step = params_.step_mm;
    rp.min_step = 1e-9 * params_.step_mm;
    Eigen::VectorXd y = seed;
    const Rkf45Result r = integrate_rkf45(rhs, 0.0, params_.max_length_mm, y, rp, after);
    if (stop != StopReason::none) return stop;
    if (!r.status.ok()) return StopReason::no_direction;
    return StopReason::length;
  }

  const TensorVolume& volume_;
  const TrackingParams& params_;
  TensorField field_;
  double cos_max_ = 0;
  bool fast_trilinear_ = false;
  double box_[3] = {0, 0, 0};   // dims - 0.5  // tensor_e1 on trilinear samples: the cell-cache path
  std::vector<float> fa_;
  std::vector<Eigen::Vector3d> e1_;
};

// Per seed: where its points lie in its worker's buffer (one growing buffer per worker instead
// of a vector per seed: far fewer allocations and page faults on 100,000 seeds).
struct SeedTrack {
  std::size_t chunk = 0, first = 0, count = 0;  // chunk: the worker whose buffer holds the points
  double length = 0;
  TrackStops stops;
  bool outside = false;
};

/// Asks for transparent huge pages on the 2 MiB-aligned interior of a large buffer that is not
/// yet touched (Linux, THP in "madvise" mode). Filling 100,000 tracks writes about 140 MB twice
/// (worker buffers, then the result); with 4 KiB pages that is ~70,000 page faults, a second of
/// system time on the VM. Only a hint: nothing changes when it is refused.
void advise_huge_pages(const void* data, std::size_t bytes) {
#ifdef __linux__
  constexpr std::uintptr_t kHuge = std::uintptr_t(2) << 20;
  if (bytes < 2 * kHuge) return;
  const std::uintptr_t b = (reinterpret_cast<std::uintptr_t>(data) + kHuge - 1) & ~(kHuge - 1);
  const std::uintptr_t e = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(kHuge - 1);
  if (e > b) madvise(reinterpret_cast<void*>(b), e - b, MADV_HUGEPAGE);
#else
  (void)data, (void)bytes;
#endif
}

/// Room for at least `more` points without a reallocation by push_back, growing by doubling
/// into a fresh, huge-page-advised block.
void ensure_room(std::vector<Eigen::Vector3f>& buf, std::size_t more) {
  if (buf.capacity() - buf.size() >= more) return;
  const std::size_t cap = std::max({buf.capacity() * 2, buf.size() + more, std::size_t(1) << 20});
  std::vector<Eigen::Vector3f> bigger;
  bigger.reserve(cap);
  advise_huge_pages(bigger.data(), cap * sizeof(Eigen::Vector3f));
  bigger.insert(bigger.end(), buf.begin(), buf.end());
  buf.swap(bigger);
}

double track_length(const Eigen::Vector3f* p, std::size_t n) {
  double l = 0;
  for (std::size_t i = 1; i < n; ++i) l += (p[i] - p[i - 1]).norm();
  return l;
}

void count(TrackingStats& s, StopReason r) {
  switch (r) {
    case StopReason::fa: ++s.stopped_by_fa; break;
    case StopReason::angle: ++s.stopped_by_angle; break;
    case StopReason::mask: ++s.stopped_by_mask; break;
    case StopReason::outside: ++s.stopped_by_outside; break;
    case StopReason::length: ++s.stopped_by_length; break;
    case StopReason::no_direction: ++s.stopped_by_no_direction; break;
    case StopReason::none: break;
  }
}

}  // namespace

TrackingResult track_streamlines(const TensorVolume& volume, const SeedSpec& seeds, const TrackingParams& params,
                                 Progress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  TrackingResult result;
  result.tracks.grid = volume.grid;
  if (volume.tensors.size() != volume.grid.voxel_count() || volume.mask.size() != volume.grid.voxel_count()) {
    result.status = Status::error(StatusCode::invalid_input, "tensor volume: tensors or mask do not match the grid size");
    return result;
  }
  if (!(params.step_mm > 0) || !(params.max_length_mm > 0)) {
    result.status = Status::error(StatusCode::invalid_input, "step_mm and max_length_mm must be > 0");
    return result;
  }
  result.status = make_seeds(volume, seeds, params.seeds_per_voxel, result.seeds);
  if (!result.status.ok()) return result;
  if (params.max_seeds && result.seeds.size() > params.max_seeds) result.seeds.resize(params.max_seeds);

  const Tracker tracker(volume, params);
  const std::size_t n = result.seeds.size();
  std::vector<SeedTrack> out(n);
  // Workers take chunks of consecutive seeds from a shared counter (on a loaded machine a
  // static split waits for the slowest thread) and append the points to their own buffer; a
  // seed's points are found again through SeedTrack::chunk (the worker) and first, and the
  // result is assembled in seed order, so it does not depend on the threads or the schedule.
  const std::size_t hw = params.threads ? params.threads : std::clamp<std::size_t>(std::thread::hardware_concurrency(), 1, 16);
  const std::size_t workers = std::max<std::size_t>(1, std::min(hw, n / 16));
  constexpr std::size_t kChunk = 256;
  std::vector<std::vector<Eigen::Vector3f>> buffers(workers);
  std::atomic<bool> cancelled{false};
  std::atomic<std::size_t> done{0}, next_chunk{0};
  auto work = [&](std::size_t worker) {
    std::vector<Eigen::Vector3f>& buf = buffers[worker];
    std::vector<Eigen::Vector3f> back;
    while (true) {
      const std::size_t begin = next_chunk.fetch_add(kChunk, std::memory_order_relaxed);
      if (begin >= n) return;
      const std::size_t end = std::min(n, begin + kChunk);
      for (std::size_t s = begin; s < end; ++s) {
        if (cancelled.load(std::memory_order_relaxed)) return;
        SeedTrack& st = out[s];
        st.chunk = worker;
        st.first = buf.size();
        const Eigen::Vector3d seed = result.seeds[s];
        if (!volume.grid.contains_voxel(tracker.field().to_voxel(seed))) {
          st.outside = true;
          continue;
        }
        const Probe p0 = tracker.probe(seed, Eigen::Vector3d::Zero());
        if (!p0.ok) {
          st.stops = {params.both_directions ? p0.why : StopReason::none, p0.why};
          continue;
        }
        back.clear();
        if (params.both_directions) st.stops.backward = tracker.half(seed, -p0.dir, back);
        ensure_room(buf, back.size() + 4096);
        buf.insert(buf.end(), back.rbegin(), back.rend());
        buf.push_back(seed.cast<float>());
        st.stops.forward = tracker.half(seed, p0.dir, buf);
        st.count = buf.size() - st.first;
        st.length = track_length(buf.data() + st.first, st.count);
        if (((done.fetch_add(1) + 1) & 255) == 0) {
          progress.report(double(done.load()) / double(n));
          if (progress.cancelled()) cancelled = true;
        }
      }
    }
  };
  {
    std::vector<std::thread> pool;
    for (std::size_t w = 1; w < workers; ++w) pool.emplace_back(work, w);
    work(0);
    for (auto& t : pool) t.join();
  }
  if (cancelled || progress.cancelled()) {
    result.status = Status::cancelled();
    return result;
  }

  TrackingStats& stats = result.stats;
  stats.seeds_tried = n;
  std::size_t total_points = 0;
  for (const auto& b : buffers) total_points += b.size();
  result.tracks.points.reserve(total_points);
  advise_huge_pages(result.tracks.points.data(), total_points * sizeof(Eigen::Vector3f));
  result.tracks.offsets.reserve(n + 1);
  for (std::size_t s = 0; s < n; ++s) {
    const SeedTrack& st = out[s];
    if (st.outside) {
      ++stats.seeds_outside;
      continue;
    }
    count(stats, st.stops.backward);
    count(stats, st.stops.forward);
    if (st.count < 2 || st.length < params.min_length_mm) {
      ++stats.rejected_short;
      continue;
    }
    if (params.max_tracks && stats.accepted >= params.max_tracks) {
      ++stats.dropped_max_tracks;
      continue;
    }
    ++stats.accepted;
    const Eigen::Vector3f* p = buffers[st.chunk].data() + st.first;
    result.tracks.points.insert(result.tracks.points.end(), p, p + st.count);
    result.tracks.offsets.push_back(result.tracks.points.size());
    result.stops.push_back(st.stops);
    result.seed_of.push_back(s);
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  progress.report(1.0);
  return result;
}

}  // namespace tessera::dti
