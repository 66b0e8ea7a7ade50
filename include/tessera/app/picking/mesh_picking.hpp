#pragma once
// Picking and selection on what an FE document draws (its shown parts): an Embree ray for a click,
// a screen-space polygon for box and lasso. CPU only: works without a GL context.
#include <cstdint>
#include <optional>
#include <span>

#include <glm/glm.hpp>

namespace tessera::app {

class MeshDocument;

struct MeshPick {
  std::int32_t shell = -1;      // element under the cursor
  std::int32_t node = -1;       // its corner nearest to the hit point
  glm::dvec3 point{0.0};        // hit point, world units
};

/// The drawn element first hit by the ray (world units), or nothing.
std::optional<MeshPick> pick(const MeshDocument& doc, const glm::dvec3& origin, const glm::dvec3& direction);

/// Selects nodes (or elements, by centroid) whose projection lies inside `polygon` (NDC, a
/// rectangle is a 4-point polygon) into the document's selection. `add` keeps the previous
/// selection. `visible_only` skips what other drawn elements hide from the camera (an Embree ray
/// per candidate) and what lies only in hidden parts. Returns how many were selected.
std::size_t select_in_polygon(MeshDocument& doc, std::span<const glm::dvec2> polygon, const glm::dmat4& view_proj, bool elements,
                              bool add, bool visible_only = false);

}  // namespace tessera::app
