// OBJ / OFF / PLY / STL writing (reading: mesh_read_text.cpp, mesh_read_binary.cpp). Done here
// because OpenMesh's halfedge mesh cannot hold the T-joints and duplicate elements an FE model may
// have.
#include <array>
#include <cstdio>
#include <cstring>

#include "formats.hpp"
#include "tessera/io/atomic_file.hpp"

namespace tessera::io::fe_detail {

void write_openmesh(const fe::FeModel& m, const std::filesystem::path& path, FeFormat format) {
  std::string out;
  char b[160];
  const auto pts = m.node_positions();
  if (format == FeFormat::obj) {
    out += "# written by tessera\n";
    for (const auto& p : pts) { std::snprintf(b, sizeof b, "v %.17g %.17g %.17g\n", p.x, p.y, p.z); out += b; }
    for (std::size_t s = 0; s < m.shell_count(); ++s) {
      const auto c = m.shell_corners(s);
      out += "f";
      for (int k = 0; k < m.shell_corner_count(s); ++k) out += " " + std::to_string(c[k] + 1);
      out += "\n";
    }
  } else if (format == FeFormat::off || format == FeFormat::ply) {
    if (format == FeFormat::off) {
      out += "OFF\n" + std::to_string(pts.size()) + " " + std::to_string(m.shell_count()) + " 0\n";
    } else {
      out += "ply\nformat ascii 1.0\nelement vertex " + std::to_string(pts.size()) +
             "\nproperty double x\nproperty double y\nproperty double z\nelement face " + std::to_string(m.shell_count()) +
             "\nproperty list uchar int vertex_indices\nend_header\n";
    }
    for (const auto& p : pts) { std::snprintf(b, sizeof b, "%.17g %.17g %.17g\n", p.x, p.y, p.z); out += b; }
    for (std::size_t s = 0; s < m.shell_count(); ++s) {
      const auto c = m.shell_corners(s);
      out += std::to_string(m.shell_corner_count(s));
      for (int k = 0; k < m.shell_corner_count(s); ++k) out += " " + std::to_string(c[k]);
      out += "\n";
    }
  } else if (format == FeFormat::stl) {  // binary; quads split along 0-2
    std::vector<std::array<std::int32_t, 3>> tris;
    for (std::size_t s = 0; s < m.shell_count(); ++s) {
      const auto c = m.shell_corners(s);
      tris.push_back({c[0], c[1], c[2]});
      if (m.shell_corner_count(s) == 4) tris.push_back({c[0], c[2], c[3]});
    }
    out.assign(80, '\0');
    std::memcpy(out.data(), "tessera binary STL", 18);
    const std::uint32_t n = std::uint32_t(tris.size());
    out.append(reinterpret_cast<const char*>(&n), 4);
    for (const auto& t : tris) {
      const glm::dvec3 nrm = glm::cross(pts[t[1]] - pts[t[0]], pts[t[2]] - pts[t[0]]);
      const double len = glm::length(nrm);
      float rec[12];
      const glm::dvec3 u = len > 0 ? nrm / len : glm::dvec3(0.0);
      rec[0] = float(u.x); rec[1] = float(u.y); rec[2] = float(u.z);
      for (int k = 0; k < 3; ++k) { rec[3 + 3 * k] = float(pts[t[k]].x); rec[4 + 3 * k] = float(pts[t[k]].y); rec[5 + 3 * k] = float(pts[t[k]].z); }
      out.append(reinterpret_cast<const char*>(rec), sizeof rec);
      out.append(2, '\0');
    }
  } else {
    throw Error(StatusCode::unsupported, "write_fe_model: not a mesh format");
  }
  write_file_atomic(path, out);
}

}  // namespace tessera::io::fe_detail
