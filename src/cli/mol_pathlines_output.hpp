#pragma once
// What `tessera mol pathlines` does after the pass: openings, optional smoothing and clustering,
// and the outputs (text or --json on stdout, --csv, --paths JSON, --pymol script). Kept apart
// from the pass so either side can change without the other.
#include <string>

#include "mol_frames.hpp"
#include "tessera/mol/solvent/pathline_clusters.hpp"
#include "tessera/mol/solvent/pathline_openings.hpp"
#include "tessera/mol/solvent/pathlines.hpp"

namespace tessera::cli {

struct PathlineOutputOptions {
  std::string top, traj, roi;          // as given; roi is the ROI's description
  std::size_t persist = 1;
  bool json = false;                   // JSON on stdout, else text
  std::string csv, paths_json, pymol;  // output files ("" = none)
  bool run_clustering = false;         // run cluster_pathlines
  bool smooth_paths = false;           // write paths smoothed with cluster.smooth_half_width
  mol::PathlineClusterParams cluster;
  mol::PathlineOpeningParams openings;
  double seconds = 0.0, pass_seconds = 0.0;  // topology + trajectory; the streaming pass
};

/// Throws Error on bad input (clustering a one-frame trajectory, NaN paths) or a failed write.
void write_pathline_outputs(const mol::PathlineResult& r, const UsedFrames& used, const PathlineOutputOptions& o);

}  // namespace tessera::cli
