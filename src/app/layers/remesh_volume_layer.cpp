#include "tessera/app/layers/remesh_volume_layer.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <unordered_set>

#include "tessera/app/mesh_document.hpp"
#include "tessera/core/status.hpp"
#include "tessera/io/params_json.hpp"

namespace tessera::app {

namespace {

constexpr int kB = fe::DistanceVolume::kBlock;

glm::ivec3 corner_offset(int k) { return {k & 1, (k >> 1) & 1, (k >> 2) & 1}; }

int floor_div(int a) { return a >= 0 ? a / kB : -((-a + kB - 1) / kB); }
glm::ivec3 block_of(const glm::ivec3& v) { return {floor_div(v.x), floor_div(v.y), floor_div(v.z)}; }

// Voxel or block coordinates (a little below 0 too) as one key.
std::uint64_t key_of(const glm::ivec3& v) {
  const auto u = [](int a) { return std::uint64_t(std::uint32_t(a + (1 << 20)) & 0x1fffff); };
  return (u(v.x) << 42) | (u(v.y) << 21) | u(v.z);
}

// A block and a one-voxel rim round it (voxels o-1 .. o+8 per axis), NaN where invalid: the cells
// that touch the block are read from here instead of eight hash look-ups per cell.
constexpr int kN = kB + 2;
struct Neighbourhood {
  std::array<float, kN * kN * kN> d;
  static int at(int x, int y, int z) { return ((z + 1) * kN + (y + 1)) * kN + (x + 1); }  // local -1 .. 8
};

}  // namespace

// [SECTION] diagnosis

VolumeDiagnosis diagnose_volume(const fe::DistanceVolume& vol, Progress& progress) {
  VolumeDiagnosis out;
  out.memory_bytes = vol.memory_bytes();
  const std::vector<glm::ivec3> blocks = vol.blocks();
  std::unordered_set<std::uint64_t> stored;
  for (const glm::ivec3& b : blocks) stored.insert(key_of(block_of(b)));
  const float h = float(vol.voxel_size());
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::unordered_set<std::uint64_t> listed;  // invalid voxels already in invalid_edge
  Neighbourhood n;
  for (std::size_t bi = 0; bi < blocks.size(); ++bi) {
    if (bi % 64 == 0) {
      progress.check();
      progress.report(double(bi) / double(blocks.size()));
    }
    const glm::ivec3 o = blocks[bi];
    const glm::ivec3 own = block_of(o);
    for (int z = -1; z <= kB; ++z)
      for (int y = -1; y <= kB; ++y)
        for (int x = -1; x <= kB; ++x) n.d[std::size_t(Neighbourhood::at(x, y, z))] = vol.distance(o + glm::ivec3(x, y, z)).value_or(nan);
    // The block's own voxels.
    for (int z = 0; z < kB; ++z)
      for (int y = 0; y < kB; ++y)
        for (int x = 0; x < kB; ++x) {
          const float d = n.d[std::size_t(Neighbourhood::at(x, y, z))];
          if (std::isnan(d)) continue;
          const glm::ivec3 v = o + glm::ivec3(x, y, z);
          const bool rim = vol.beyond_rim(v);
          ++out.valid;
          out.beyond_rim_total += rim;
          if (!(std::abs(d) < h)) continue;
          (rim ? out.beyond_rim : d < 0 ? out.near_negative : out.near_positive).push_back(v);
        }
    // Cells with a corner in this block (lowest corner o-1 .. o+7). A cell touches up to eight
    // blocks: the block of its first corner that lies in a stored block takes it, so each is seen once.
    for (int z = -1; z < kB; ++z)
      for (int y = -1; y < kB; ++y)
        for (int x = -1; x < kB; ++x) {
          const glm::ivec3 c = o + glm::ivec3(x, y, z);
          if (x < 0 || y < 0 || z < 0) {  // else its first corner is in this block
            glm::ivec3 owner(std::numeric_limits<int>::min());
            for (int k = 0; k < 8; ++k)
              if (const glm::ivec3 b = block_of(c + corner_offset(k)); stored.count(key_of(b))) {
                owner = b;
                break;
              }
            if (owner != own) continue;
          }
          bool neg = false, pos = false, all_valid = true;
          std::array<float, 8> v{};
          for (int k = 0; k < 8; ++k) {
            const glm::ivec3 l = glm::ivec3(x, y, z) + corner_offset(k);
            v[std::size_t(k)] = n.d[std::size_t(Neighbourhood::at(l.x, l.y, l.z))];
            if (std::isnan(v[std::size_t(k)])) all_valid = false;
            else (v[std::size_t(k)] < 0 ? neg : pos) = true;
          }
          if (!neg || !pos) continue;
          if (all_valid) {
            out.crossed_cells.push_back(c);
            continue;
          }
          for (int k = 0; k < 8; ++k)
            if (std::isnan(v[std::size_t(k)]) && listed.insert(key_of(c + corner_offset(k))).second) out.invalid_edge.push_back(c + corner_offset(k));
        }
  }
  progress.report(1.0);
  return out;
}

std::function<std::shared_ptr<const RemeshVolume>(Progress&)> prepare_remesh_volume(const fe::FeModel& model, std::int32_t part,
                                                                                     const fe::VolumeParams& params) {
  auto copy = std::make_shared<const fe::FeModel>(model);
  const auto span = model.part_shells(part);
  std::vector<std::int32_t> shells(span.begin(), span.end());
  const std::int64_t part_id = model.part(std::size_t(part)).id;
  const std::uint64_t revision = model.revision();
  return [copy, shells = std::move(shells), params, part_id, revision](Progress& p) {
    auto v = std::make_shared<RemeshVolume>();
    v->part_id = part_id;
    v->params = params;
    v->model_revision = revision;
    p.set_stage("distance volume");
    v->result = fe::build_distance_volume(*copy, shells, params, p);
    throw_if_failed(v->result.status);
    p.set_stage("sorting voxels");
    v->diagnosis = diagnose_volume(v->result.volume, p);
    return std::shared_ptr<const RemeshVolume>(std::move(v));
  };
}

// [SECTION] layer

namespace {

// Thins `n` items to at most `budget`, evenly: take item i when floor((i+1) b / n) moves.
struct Thinning {
  std::size_t n, budget;
  bool take(std::size_t i) const { return n <= budget || ((i + 1) * budget) / n != (i * budget) / n; }
  /// How many of items [a, b) are taken, without walking them (the label asks every frame).
  std::size_t kept_in(std::size_t a, std::size_t b) const { return n <= budget ? b - a : (b * budget) / n - (a * budget) / n; }
};

std::string with_commas(std::size_t v) {
  const std::string digits = std::to_string(v);
  std::string s;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) s += ',';
    s += digits[i];
  }
  return s;
}

}  // namespace

nlohmann::json RemeshVolumeLayer::settings() const { return io::write_fields(remesh_volume_layer_fields, params_); }

void RemeshVolumeLayer::apply_settings(const nlohmann::json& s) {
  if (!s.is_object()) return;
  RemeshVolumeSettings p = params_;
  io::read_fields(remesh_volume_layer_fields, s, p, "session: mesh");
  params_ = p;
  touch();
}

void RemeshVolumeLayer::set_volume(std::shared_ptr<const RemeshVolume> volume) {
  volume_ = std::move(volume);
  touch();
}

bool RemeshVolumeLayer::stale() const { return volume_ && volume_->model_revision != doc_.model().revision(); }

std::uint64_t RemeshVolumeLayer::source_revision() const { return doc_.model().revision(); }  // the origin moves with the model

VolumeDrawCounts RemeshVolumeLayer::draw_counts() const {
  VolumeDrawCounts c;
  if (!volume_) return c;
  const VolumeDiagnosis& g = volume_->diagnosis;
  const std::size_t invalid = params_.invalid_edge ? g.invalid_edge.size() : 0;
  const std::size_t neg = params_.near_voxels ? g.near_negative.size() : 0, pos = params_.near_voxels ? g.near_positive.size() : 0;
  const std::size_t rim = params_.beyond_rim ? g.beyond_rim.size() : 0;
  const std::size_t cap = std::size_t(params_.max_spheres);
  c.spheres_wanted = invalid + neg + pos + rim;
  c.invalid_edge = std::min(invalid, cap);
  // The rest share what is left, thinned alike (Thinning over them in one sequence).
  const Thinning rest{neg + pos + rim, cap - c.invalid_edge};
  const auto kept_of = [&](std::size_t first, std::size_t count) { return rest.kept_in(first, first + count); };
  c.beyond_rim = kept_of(0, rim);
  c.near_negative = kept_of(rim, neg);
  c.near_positive = kept_of(rim + neg, pos);
  c.cells_wanted = params_.cells ? g.crossed_cells.size() : 0;
  c.cells = std::min(c.cells_wanted, std::size_t(params_.max_cells));
  return c;
}

std::string RemeshVolumeLayer::label() const {
  if (!volume_) return "remesh volume: recompute (Repair > Remeshing > Show volume)";
  const VolumeDrawCounts c = draw_counts();
  std::string s = "remesh volume of part " + std::to_string(volume_->part_id) + ": " + with_commas(c.spheres()) + " voxels";
  if (params_.cells) s += ", " + with_commas(c.cells) + " cells";
  if (c.capped())
    s += " (capped: " + with_commas(c.spheres_wanted) + " voxels" + (params_.cells ? ", " + with_commas(c.cells_wanted) + " cells" : "") + ")";
  if (stale()) s += " (the model changed since: recompute)";
  return s;
}

void RemeshVolumeLayer::build(LayerBatches& out) {
  if (!volume_) return;
  const fe::DistanceVolume& vol = volume_->result.volume;
  const VolumeDiagnosis& g = volume_->diagnosis;
  const glm::dvec3 origin = doc_.origin();
  const float h = float(vol.voxel_size());
  const auto rel = [&](const glm::ivec3& v) { return glm::vec3(vol.position(v) - origin); };
  const VolumeDrawCounts counts = draw_counts();
  // One batch per kind, so each keeps its own colour and radius and a test can tell them apart.
  const auto spheres = [&](const std::vector<glm::ivec3>& voxels, Rgba color, float radius, const Thinning& thin, std::size_t first) {
    SphereData& s = out.spheres.emplace_back();
    s.origin = origin;
    for (std::size_t i = 0; i < voxels.size(); ++i)
      if (thin.take(first + i)) {
        s.center_radius.push_back(glm::vec4(rel(voxels[i]), radius * h));
        s.colors.push_back(color);
      }
    if (s.colors.empty()) out.spheres.pop_back();
  };
  const std::size_t rim = params_.beyond_rim ? g.beyond_rim.size() : 0, neg = params_.near_voxels ? g.near_negative.size() : 0;
  const std::size_t pos = params_.near_voxels ? g.near_positive.size() : 0;
  const Thinning rest{rim + neg + pos, std::size_t(params_.max_spheres) - counts.invalid_edge};
  if (params_.invalid_edge) spheres(g.invalid_edge, invalid_color, invalid_radius, Thinning{g.invalid_edge.size(), counts.invalid_edge}, 0);
  if (params_.beyond_rim) spheres(g.beyond_rim, beyond_rim_color, sphere_radius, rest, 0);
  if (params_.near_voxels) {
    spheres(g.near_negative, negative_color, sphere_radius, rest, rim);
    spheres(g.near_positive, positive_color, sphere_radius, rest, rim + neg);
  }
  if (!params_.cells || g.crossed_cells.empty()) return;
  LineData& lines = out.lines.emplace_back();
  lines.origin = origin;
  const Thinning thin{g.crossed_cells.size(), counts.cells};
  for (std::size_t i = 0; i < g.crossed_cells.size(); ++i) {
    if (!thin.take(i)) continue;
    const glm::ivec3 c = g.crossed_cells[i];
    for (int k = 0; k < 8; ++k)  // each corner to its neighbours along +x, +y, +z within the cube: 12 edges
      for (int axis = 0; axis < 3; ++axis) {
        const glm::ivec3 a = corner_offset(k);
        if (a[axis] == 1) continue;
        glm::ivec3 b = a;
        b[axis] = 1;
        lines.add(rel(c + a), rel(c + b), cell_color, 1.0f);
      }
  }
}

}  // namespace tessera::app
