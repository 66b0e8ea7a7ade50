#pragma once
// Solvent pathlines as a PyMOL script (thesis §3.6.2: "a python script for PyMOL is provided
// with the tool"): CGO objects
//   pathlines          every path as cylinders coloured by time, red → yellow → cyan → blue
//                      from the first frame to the last (thesis Fig. 3.28);
//   pathline_<resid>   the same, one object per molecule (optional);
//   clusters           a sphere per cluster: slow clusters green, helper clusters grey;
//   edges              each edge's cubic Bézier sampled into cylinders, radius by weight,
//                      yellow at its start to blue at its end (the direction, thesis Fig. 3.32);
//   openings           a magenta sphere per opening, radius growing with its point count.
// The script is Python (`pymol -cq OUT.py`, or `run OUT.py` inside PyMOL); a name ending in .pml
// gets the same code inside a `python` … `python end` block, which `@OUT.pml` runs.
#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "tessera/mol/solvent/pathline_clusters.hpp"
#include "tessera/mol/solvent/pathline_openings.hpp"

namespace tessera::io {

struct PymolPath {
  std::span<const glm::vec3> positions;  // Å, one per frame
  std::size_t first_frame = 0;           // frame of positions[0] (0-based, for the time colour)
  int resid = 0;                         // the molecule (object pathline_<resid>)
};

struct PymolPathlineScene {
  std::vector<PymolPath> paths;
  std::size_t frame_count = 1;                          // frames of the trajectory: the time colour's range
  const mol::PathlineClusterResult* clusters = nullptr;  // clusters and edges, or none
  const mol::PathlineOpeningResult* openings = nullptr;  // openings, or none
  bool per_molecule = true;    // also one object per molecule
  double path_radius = 0.1;    // Å: pathline cylinders
  double edge_radius = 0.25;   // Å: an edge of weight 1; the heaviest edge gets 4×
  int edge_samples = 16;       // cylinders per Bézier edge
};

/// The script's text; `pml` wraps it in a python block.
std::string pymol_pathline_script(const PymolPathlineScene& scene, bool pml = false);

/// Writes the script atomically (io::write_file_atomic); a .pml name gets the python block.
void write_pymol_pathlines(const std::filesystem::path& path, const PymolPathlineScene& scene);

/// Time colour of thesis Fig. 3.28 at t in [0, 1]: red, yellow, cyan, blue at 0, 1/3, 2/3, 1.
glm::vec3 pathline_time_colour(double t);

}  // namespace tessera::io
