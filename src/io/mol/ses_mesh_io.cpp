#include "tessera/io/mol/ses_mesh_io.hpp"

#include <algorithm>
#include <bit>
#include <cctype>
#include <cstdio>
#include <ostream>
#include <string>

#include "tessera/core/status.hpp"
#include "tessera/io/atomic_file.hpp"

namespace tessera::io {
namespace {

template <class T>
void put_le(std::ostream& os, T value) {
  static_assert(std::endian::native == std::endian::little, "PLY writer assumes a little-endian host");
  os.write(reinterpret_cast<const char*>(&value), sizeof(T));
}

void write_obj(std::ostream& os, std::span<const glm::dvec3> v, std::span<const std::array<std::uint32_t, 3>> t) {
  os << "# tessera SES mesh: " << v.size() << " vertices, " << t.size() << " triangles\n";
  char line[128];
  for (const auto& p : v) {
    const int n = std::snprintf(line, sizeof line, "v %.6f %.6f %.6f\n", p.x, p.y, p.z);
    os.write(line, n);
  }
  for (const auto& f : t) {
    const int n = std::snprintf(line, sizeof line, "f %u %u %u\n", f[0] + 1, f[1] + 1, f[2] + 1);
    os.write(line, n);
  }
}

void write_ply(std::ostream& os, std::span<const glm::dvec3> v, std::span<const std::array<std::uint32_t, 3>> t) {
  os << "ply\nformat binary_little_endian 1.0\ncomment tessera SES mesh\nelement vertex " << v.size()
     << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << t.size()
     << "\nproperty list uchar uint vertex_indices\nend_header\n";
  for (const auto& p : v) put_le(os, float(p.x)), put_le(os, float(p.y)), put_le(os, float(p.z));
  for (const auto& f : t) {
    put_le(os, std::uint8_t(3));
    for (auto i : f) put_le(os, std::uint32_t(i));
  }
}

}  // namespace

MeshFormat mesh_format_of(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (ext == ".obj") return MeshFormat::obj;
  if (ext == ".ply") return MeshFormat::ply;
  throw Error(StatusCode::invalid_input, path.string() + ": mesh format by extension, .obj or .ply");
}

void write_triangle_mesh(const std::filesystem::path& path, std::span<const glm::dvec3> vertices,
                         std::span<const std::array<std::uint32_t, 3>> triangles) {
  const MeshFormat format = mesh_format_of(path);
  for (const auto& f : triangles)
    for (auto i : f)
      if (i >= vertices.size()) throw Error(StatusCode::invalid_input, "mesh triangle refers to a missing vertex");
  write_file_atomic(path, [&](std::ostream& os) {
    if (format == MeshFormat::obj) write_obj(os, vertices, triangles);
    else write_ply(os, vertices, triangles);
  });
}

}  // namespace tessera::io
