#pragma once
// What the pathlines layer shows, written to a file (docs/pathlines.md "In the workbench"): the
// smoothed paths (direct mode, or clustered with show_paths), and in clustered mode the clusters
// and the edges as drawn (an edge the guard refuses goes out straight, as on screen). Both
// writers are atomic (io::write_file_atomic) and throw Error when there is nothing to write or
// the file cannot be written.
#include <cstddef>
#include <filesystem>

namespace tessera::app {

class PathlinesLayer;

struct PathlinesExportCounts {
  std::size_t paths = 0, clusters = 0, edges = 0;  // what went into the file
};

/// A PyMOL script (io::write_pymol_pathlines; a .pml name gets the python block): objects
/// pathlines and pathline_<resid>, and in clustered mode clusters and edges.
PathlinesExportCounts export_pathlines_pymol(PathlinesLayer& layer, const std::filesystem::path& path);

/// JSON with the keys of `tessera mol pathlines --paths` (frames, frame_dt_ps,
/// smooth_half_width, path_count, paths [{resid, resname, first_frame, last_frame,
/// path_first_frame, positions}]) and, in clustered mode, those of --json's clusters and edges.
PathlinesExportCounts export_pathlines_json(PathlinesLayer& layer, const std::filesystem::path& path);

}  // namespace tessera::app
