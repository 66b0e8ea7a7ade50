#include "tessera/mol/haptics/atom_path.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace tessera::mol {
namespace {

// Minimum-image step between consecutive frames: the remaining jump through the cell is removed
// with whole cell vectors (triclinic cells reduced column by column, c first, as GROMACS does).
glm::dvec3 minimum_image_step(glm::dvec3 d, const Box& box, bool& jumped) {
  if (!box.present) return d;
  const glm::dmat3 m(box.matrix());
  for (int c = 2; c >= 0; --c) {
    const double len = m[c][c];
    if (len <= 0.0) continue;
    const double k = std::round(d[c] / len);
    if (k != 0.0) {
      d -= k * m[c];
      jumped = true;
    }
  }
  return d;
}

}  // namespace

AtomPath extract_atom_path(TrajectoryReader& reader, std::size_t atom, const FrameTransform& transform, Progress& progress) {
  AtomPath path;
  path.atom = atom;
  if (atom >= reader.atom_count()) {
    path.status = Status::error(StatusCode::invalid_input, "atom " + std::to_string(atom) + " is beyond the " +
                                                               std::to_string(reader.atom_count()) + " atoms of the trajectory");
    return path;
  }
  const std::size_t n = reader.frame_count();
  path.positions.reserve(n);
  Frame frame;
  double first_time = 0.0;
  glm::dvec3 previous_raw(0.0), unwrapped_prev(0.0);  // steps are taken between the positions read, then accumulated
  path.status = capture_status([&] {
    for (std::size_t i = 0; i < n; ++i) {
      progress.check();
      reader.read_frame(i, frame);
      if (transform) transform(frame);  // the view's frame: the felt path is the drawn one
      if (frame.positions.size() <= atom)
        throw Error(StatusCode::parse_error, "frame " + std::to_string(i) + " has " + std::to_string(frame.positions.size()) +
                                                 " atoms, fewer than the atom grabbed");
      const glm::dvec3 p(frame.positions[atom]);
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        throw Error(StatusCode::parse_error, "frame " + std::to_string(i) + ": the atom's position is not finite");
      glm::dvec3 u = p;
      if (path.positions.empty()) {
        first_time = frame.time_ps;
      } else {
        bool jumped = false;
        u = unwrapped_prev + minimum_image_step(p - previous_raw, frame.box, jumped);
        path.unwrapped_jumps += jumped;
      }
      previous_raw = p;
      unwrapped_prev = u;
      path.positions.push_back(u);
      if (i == 1) path.frame_dt_ps = frame.time_ps - first_time;
      progress.report(static_cast<long long>(i + 1), static_cast<long long>(n));
    }
  });
  if (path.status.code == StatusCode::parse_error)
    path.status.message = "path ends at frame " + std::to_string(path.positions.size()) + ": " + path.status.message;
  return path;
}

std::vector<glm::dvec3> smooth_path(std::span<const glm::dvec3> positions, int half_width) {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(positions.size());
  std::vector<glm::dvec3> out(positions.begin(), positions.end());
  if (half_width <= 0 || n < 3) return out;
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    // Symmetric window shrunk at the ends: an asymmetric one would shift the path in time.
    const std::ptrdiff_t w = std::min<std::ptrdiff_t>({half_width, i, n - 1 - i});
    glm::dvec3 sum(0.0);
    for (std::ptrdiff_t k = i - w; k <= i + w; ++k) sum += positions[static_cast<std::size_t>(k)];
    out[static_cast<std::size_t>(i)] = sum / double(2 * w + 1);
  }
  return out;
}

}  // namespace tessera::mol
