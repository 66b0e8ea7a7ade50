#include "tessera/mol/solvent/pathline_openings.hpp"

#include <cmath>
#include <string>

#include "spatial_grid.hpp"

namespace tessera::mol {

namespace {

bool finite(const glm::dvec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

}  // namespace

OpeningVisit opening_visit(const Pathline& v, std::size_t frames) {
  OpeningVisit o;
  // positions start at path_first_frame (earlier than first_frame when the path is extended).
  const std::size_t in = v.first_frame - v.path_first_frame, out = v.last_frame - v.path_first_frame;
  if (!v.positions.empty()) {
    o.entry = glm::dvec3(v.positions[std::min(in, v.positions.size() - 1)]);
    o.exit = glm::dvec3(v.positions[std::min(out, v.positions.size() - 1)]);
  }
  o.entered = v.first_frame > 0;
  o.left = v.last_frame + 1 < frames;
  return o;
}

PathlineOpeningResult find_openings(std::span<const OpeningVisit> visits, const PathlineOpeningParams& params) {
  PathlineOpeningResult r;
  if (!(params.merge_distance >= 0.0) || !std::isfinite(params.merge_distance)) {
    std::string m = "openings: merge_distance must be a finite distance >= 0 Å, got ";
    m += std::to_string(params.merge_distance);
    r.status = Status::error(StatusCode::invalid_input, m);
    return r;
  }
  std::vector<glm::dvec3> points;
  points.reserve(2 * visits.size());
  for (std::size_t i = 0; i < visits.size(); ++i) {
    if (!finite(visits[i].entry) || !finite(visits[i].exit)) {
      std::string m = "openings: visit ";
      m += std::to_string(i);
      m += " has a non-finite entry or exit point";
      r.status = Status::error(StatusCode::invalid_input, m);
      return r;
    }
    points.push_back(visits[i].entry);
    points.push_back(visits[i].exit);
  }
  const std::vector<std::uint32_t> group = detail::single_linkage(points, params.merge_distance);
  std::uint32_t count = 0;
  for (std::uint32_t g : group) count = std::max(count, g + 1);
  r.openings.resize(count);
  for (std::size_t k = 0; k < points.size(); ++k) {
    r.openings[group[k]].centre += points[k];
    ++r.openings[group[k]].point_count;
  }
  for (PathOpening& o : r.openings) o.centre /= double(o.point_count);
  r.entry_opening.resize(visits.size());
  r.exit_opening.resize(visits.size());
  for (std::size_t i = 0; i < visits.size(); ++i) {
    r.entry_opening[i] = group[2 * i];
    r.exit_opening[i] = group[2 * i + 1];
    r.openings[group[2 * i]].in_count += visits[i].entered;
    r.openings[group[2 * i + 1]].out_count += visits[i].left;
  }
  return r;
}

}  // namespace tessera::mol
