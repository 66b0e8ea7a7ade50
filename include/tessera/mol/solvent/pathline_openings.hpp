#pragma once
// Openings of a region of interest (AQUA-DUCT's "inlets"; thesis §3.6.2: "statistics on which
// exit these water molecules take"): the point where each visit enters the ROI (its first vertex
// inside) and where it leaves (its last vertex inside), grouped by single linkage over a
// distance. Per opening: its centre, how many points it holds, how many visits came IN through
// it (visits starting after frame 0) and went OUT through it (visits ending before the last
// frame). A visit already inside at frame 0 or still inside at the end contributes its point to
// an opening but no IN / OUT: such points lie anywhere inside and may form openings of their own
// with IN = OUT = 0.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/ext/vector_double3.hpp>

#include "tessera/core/params.hpp"
#include "tessera/core/status.hpp"
#include "tessera/mol/solvent/pathlines.hpp"

namespace tessera::mol {

struct PathlineOpeningParams {
  double merge_distance = 2.5;  // Å: entry / exit points linked by steps this short form one opening
};

inline const FieldTable<PathlineOpeningParams> pathline_opening_fields{
    "pathline_openings", "Openings of a pathline ROI: where visits enter and leave (AQUA-DUCT inlets)", {
        field<&PathlineOpeningParams::merge_distance>("merge_distance", range(0.0, 100.0), "Å",
                                                       "entry / exit points closer than this (single linkage) form one opening")
            .alias("--opening-distance"),
    }};

/// Where one visit crossed into and out of the ROI.
struct OpeningVisit {
  glm::dvec3 entry{0.0};  // Å: first vertex inside
  glm::dvec3 exit{0.0};   // Å: last vertex inside
  bool entered = false;   // the visit started after frame 0 (the molecule came in)
  bool left = false;      // the visit ended before the last frame (the molecule went out)
};

struct PathOpening {
  glm::dvec3 centre{0.0};       // Å: mean of its points
  std::size_t point_count = 0;  // entry and exit points in it
  std::size_t in_count = 0;     // visits that came in through it
  std::size_t out_count = 0;    // visits that went out through it
};

struct PathlineOpeningResult {
  std::vector<PathOpening> openings;        // in the order of their first point (visit order)
  std::vector<std::uint32_t> entry_opening;  // per visit: the opening of its entry point
  std::vector<std::uint32_t> exit_opening;   // per visit: the opening of its exit point
  Status status;                             // ok, or invalid_input (NaN point, bad distance)
};

/// The entry / exit of a recorded visit; `frames` is the number of frames read (for `left`).
OpeningVisit opening_visit(const Pathline& visit, std::size_t frames);

/// Groups the visits' entry and exit points into openings (single linkage, grid, O(n)).
PathlineOpeningResult find_openings(std::span<const OpeningVisit> visits, const PathlineOpeningParams& params = {});

}  // namespace tessera::mol
