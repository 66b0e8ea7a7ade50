#include "tessera/core/triangle_bvh.hpp"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "tessera/core/status.hpp"

namespace tessera {

struct TriangleBvh::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  glm::dvec3 shift{0.0};                     // Embree is single precision: store relative to the centre
  std::vector<glm::vec3> verts;              // relative to shift
  std::vector<std::uint32_t> tris;           // three past the last triangle: Embree's padding
  std::size_t triangle_count = 0;
};

// Exact closest point on a triangle (Ericson, Real-Time Collision Detection, 5.1.5).
glm::dvec3 closest_point_on_triangle(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  glm::dvec3 ab = b - a, ac = c - a, ap = p - a;
  double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  glm::dvec3 bp = p - b;
  double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  glm::dvec3 cp = p - c;
  double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

namespace {

struct QueryState {
  const TriangleBvh::Impl* impl;
  glm::dvec3 query;  // relative to shift
  ClosestPoint best;
  bool found = false;
  const std::int32_t* group = nullptr;  // with closest_point_in: only triangles of `wanted`
  std::int32_t wanted = 0;
};

bool closest_callback(RTCPointQueryFunctionArguments* args) {
  auto* s = static_cast<QueryState*>(args->userPtr);
  if (s->group && s->group[args->primID] != s->wanted) return false;
  const auto* t = &s->impl->tris[std::size_t(args->primID) * 3];
  glm::dvec3 a(s->impl->verts[t[0]]), b(s->impl->verts[t[1]]), c(s->impl->verts[t[2]]);
  glm::dvec3 q = closest_point_on_triangle(s->query, a, b, c);
  double d = glm::length(q - s->query);
  if (d < args->query->radius) {
    args->query->radius = float(d);
    s->best = {args->primID, q, d};
    s->found = true;
    return true;  // the search radius shrank
  }
  return false;
}

struct NearState {
  const TriangleBvh::Impl* impl;
  glm::dvec3 query;
  double radius;
  std::vector<std::uint32_t>* out;
};

bool near_callback(RTCPointQueryFunctionArguments* args) {
  auto* s = static_cast<NearState*>(args->userPtr);
  const auto* t = &s->impl->tris[std::size_t(args->primID) * 3];
  const glm::dvec3 a(s->impl->verts[t[0]]), b(s->impl->verts[t[1]]), c(s->impl->verts[t[2]]);
  if (glm::length(closest_point_on_triangle(s->query, a, b, c) - s->query) <= s->radius) s->out->push_back(args->primID);
  return false;  // the radius stays: every triangle within it is wanted
}

}  // namespace

TriangleBvh::TriangleBvh(std::span<const glm::dvec3> positions, std::span<const std::uint32_t> triangles)
    : impl_(std::make_unique<Impl>()) {
  if (triangles.size() % 3) throw Error(StatusCode::invalid_input, "bvh: triangle index count is not a multiple of 3");
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-lo);
  for (auto& p : positions) { lo = glm::min(lo, p); hi = glm::max(hi, p); }
  impl_->shift = positions.empty() ? glm::dvec3(0) : 0.5 * (lo + hi);
  // Embree reads the last vertex and index with 16-byte loads: one element of padding past each
  // (its shared-buffer rule), not counted in the geometry.
  impl_->verts.reserve(positions.size() + 1);
  for (auto& p : positions) impl_->verts.emplace_back(p - impl_->shift);
  impl_->verts.emplace_back(0.0f);
  impl_->tris.reserve(triangles.size() + 3);
  impl_->tris.assign(triangles.begin(), triangles.end());
  for (auto i : impl_->tris)
    if (i >= positions.size()) throw Error(StatusCode::invalid_input, "bvh: triangle index out of range");
  impl_->device = rtcNewDevice("threads=1");
  if (!impl_->device) throw Error(StatusCode::internal, "bvh: cannot create an Embree device");
  impl_->scene = rtcNewScene(impl_->device);
  RTCGeometry geom = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
  impl_->triangle_count = impl_->tris.size() / 3;
  impl_->tris.insert(impl_->tris.end(), 3, 0u);
  rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, impl_->verts.data(), 0, sizeof(glm::vec3),
                             positions.size());
  rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, impl_->tris.data(), 0, 3 * sizeof(std::uint32_t),
                             impl_->triangle_count);
  rtcCommitGeometry(geom);
  rtcAttachGeometry(impl_->scene, geom);
  rtcReleaseGeometry(geom);
  rtcCommitScene(impl_->scene);
}

TriangleBvh::~TriangleBvh() {
  if (impl_->scene) rtcReleaseScene(impl_->scene);
  if (impl_->device) rtcReleaseDevice(impl_->device);
}

namespace {

// One Embree point query about `rel` (relative to the shift) within `radius`.
void point_query(RTCScene scene, const glm::dvec3& rel, double radius, RTCPointQueryFunction callback, void* state) {
  RTCPointQuery q;
  q.x = float(rel.x); q.y = float(rel.y); q.z = float(rel.z);
  q.radius = float(std::min(radius, 3.0e38));
  q.time = 0;
  RTCPointQueryContext ctx;
  rtcInitPointQueryContext(&ctx);
  rtcPointQuery(scene, &q, &ctx, callback, state);
}

}  // namespace

std::vector<std::uint32_t> TriangleBvh::triangles_near(const glm::dvec3& p, double radius) const {
  std::vector<std::uint32_t> out;
  triangles_near(p, radius, out);
  return out;
}

void TriangleBvh::triangles_near(const glm::dvec3& p, double radius, std::vector<std::uint32_t>& out) const {
  out.clear();
  NearState state{impl_.get(), p - impl_->shift, radius, &out};
  point_query(impl_->scene, state.query, radius, near_callback, &state);
}

std::size_t TriangleBvh::triangle_count() const { return impl_->triangle_count; }

std::optional<RayHit> TriangleBvh::intersect(const glm::dvec3& origin, const glm::dvec3& direction, double max_t) const {
  glm::dvec3 d = glm::normalize(direction), o = origin - impl_->shift;
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRayHit rh{};
  rh.ray.org_x = float(o.x); rh.ray.org_y = float(o.y); rh.ray.org_z = float(o.z);
  rh.ray.dir_x = float(d.x); rh.ray.dir_y = float(d.y); rh.ray.dir_z = float(d.z);
  rh.ray.tnear = 0.0f;
  rh.ray.tfar = float(std::min(max_t, 3.0e38));
  rh.ray.mask = 0xffffffffu;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &ctx, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
  return RayHit{rh.hit.primID, rh.ray.tfar, origin + d * double(rh.ray.tfar)};
}

std::optional<ClosestPoint> TriangleBvh::closest_point(const glm::dvec3& p, double max_distance) const {
  return closest_point_in(p, {}, 0, max_distance);
}

std::optional<ClosestPoint> TriangleBvh::closest_point_in(const glm::dvec3& p, std::span<const std::int32_t> group,
                                                          std::int32_t wanted, double max_distance) const {
  if (!group.empty() && group.size() != impl_->triangle_count)
    throw Error(StatusCode::invalid_input, "bvh: one group per triangle expected");
  QueryState state{impl_.get(), p - impl_->shift, {}, false, group.empty() ? nullptr : group.data(), wanted};
  point_query(impl_->scene, state.query, max_distance, closest_callback, &state);
  if (!state.found) return std::nullopt;
  state.best.point += impl_->shift;
  return state.best;
}

}  // namespace tessera
