#pragma once
// Writers for a triangle mesh such as build_ses_mesh's (mol/surface/ses_mesh.hpp): Wavefront OBJ
// (text, "v x y z" then "f a b c", 1-based) and binary little-endian PLY (float xyz, uchar-count
// uint32 face lists). Written atomically (io/atomic_file.hpp): a failed write leaves the old file.
#include <array>
#include <cstdint>
#include <filesystem>
#include <span>

#include <glm/vec3.hpp>

namespace tessera::io {

enum class MeshFormat { obj, ply };

/// The format from the extension (.obj, .ply; case-insensitive); throws Error(invalid_input) on another.
MeshFormat mesh_format_of(const std::filesystem::path& path);

/// Writes the mesh in the format its extension names; throws Error(io_error or invalid_input).
void write_triangle_mesh(const std::filesystem::path& path, std::span<const glm::dvec3> vertices,
                         std::span<const std::array<std::uint32_t, 3>> triangles);

}  // namespace tessera::io
