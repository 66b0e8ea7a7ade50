#pragma once
// The cartoon representation (thesis §3.3.2, Figs. 3.8–3.13): a cubic B-spline through the Cα
// atoms (four successive residues per section, sections joined smoothly), the ribbon oriented by
// a second spline through Cα shifted along C→O with flips over π/2 corrected, and per spline
// segment the cross-section of its residue's secondary structure: helices as bevelled ribbons,
// strands as boxes with an arrow head on their last section, coil and turns as n-gon tubes.
// Chain breaks (a missing residue, Cα–Cα over break_distance) end a piece; nucleic acids get a
// tube through their phosphates. Geometry is plain triangles on the CPU, one vertex stream, so a
// layer hands it to the renderer as a mesh batch and tests see what is drawn. docs/cartoon.md.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "tessera/core/params.hpp"
#include "tessera/core/progress.hpp"
#include "tessera/core/status.hpp"
#include "tessera/mol/cartoon/cartoon_topology.hpp"
#include "tessera/mol/structure/molecule.hpp"

namespace tessera::mol {

struct CartoonParams {
  int segments_per_section = 12;  // spline segments between two successive Cα (thesis default 12)
  int tube_sides = 8;             // corners of the coil/turn tube's cross-section
  float coil_radius = 0.3f;       // Å
  float helix_width = 2.4f;       // Å
  float helix_thickness = 0.5f;   // Å
  float sheet_width = 2.0f;       // Å
  float sheet_thickness = 0.5f;   // Å
  float arrow_width = 3.2f;       // Å, the arrow head's base on a strand's last section
  float nucleic_radius = 0.8f;    // Å, the phosphate-trace tube
  float break_distance = 4.2f;    // Å: successive Cα farther apart end the piece (P: nucleic_break_distance)
  bool flip_correction = true;    // turn an orientation over π/2 from the previous one back
  // Added by the library (docs/cartoon.md):
  float nucleic_break_distance = 8.0f;  // Å: successive P farther apart end a nucleic piece (P–P is 5.5–7.5 Å)
  bool interpolate = false;             // false: Cα are the control points (thesis, the curve approximates);
                                        // true: control points solved so the curve passes through every Cα
  int max_threads = 0;                  // chains built in parallel on up to this many threads; 0 = all cores
};

inline const FieldTable<CartoonParams> cartoon_fields{"cartoon", "Cartoon: B-spline backbone, ribbons, arrows, tubes (thesis §3.3.2)", {
    field<&CartoonParams::segments_per_section>("segments_per_section", range(1, 64), "", "spline segments between two successive C-alpha"),
    field<&CartoonParams::tube_sides>("tube_sides", range(3, 32), "", "corners of the coil/turn tube cross-section"),
    field<&CartoonParams::coil_radius>("coil_radius", range(0.01, 5.0), "Å", "coil and turn tube radius"),
    field<&CartoonParams::helix_width>("helix_width", range(0.1, 10.0), "Å", "helix ribbon width"),
    field<&CartoonParams::helix_thickness>("helix_thickness", range(0.01, 5.0), "Å", "helix ribbon thickness"),
    field<&CartoonParams::sheet_width>("sheet_width", range(0.1, 10.0), "Å", "strand width"),
    field<&CartoonParams::sheet_thickness>("sheet_thickness", range(0.01, 5.0), "Å", "strand thickness"),
    field<&CartoonParams::arrow_width>("arrow_width", range(0.1, 15.0), "Å", "arrow head base width on a strand's last section"),
    field<&CartoonParams::nucleic_radius>("nucleic_radius", range(0.01, 5.0), "Å", "phosphate-trace tube radius of nucleic acids"),
    field<&CartoonParams::break_distance>("break_distance", range(1.0, 20.0), "Å", "successive C-alpha farther apart end the cartoon piece (phosphates: nucleic_break_distance)"),
    field<&CartoonParams::flip_correction>("flip_correction", "", "turn a ribbon orientation more than 90 deg from the previous one back"),
    field<&CartoonParams::nucleic_break_distance>("nucleic_break_distance", range(1.0, 30.0), "Å", "successive phosphates farther apart end the nucleic piece"),
    field<&CartoonParams::interpolate>("interpolate", "", "the curve passes through every C-alpha (else C-alpha are the control points, as the thesis)"),
    field<&CartoonParams::max_threads>("max_threads", range(0, 64), "", "threads building chains in parallel; 0 = all cores (the result is the same)"),
}};

/// Plain triangles: one vertex stream, three indices per triangle.
struct CartoonGeometry {
  std::vector<glm::vec3> positions;            // Å, the molecule's frame
  std::vector<glm::vec3> normals;              // unit, per vertex
  std::vector<std::uint32_t> triangles;        // 3 per triangle, counter-clockwise seen from outside
  std::vector<std::uint32_t> vertex_residue;   // index into Molecule::residues, per vertex (colour, picking)
};

struct CartoonResult {
  CartoonGeometry geometry;
  int pieces = 0;             // continuous backbone runs drawn (protein and nucleic)
  int chain_breaks = 0;       // runs ended inside a chain (missing residues, Cα–Cα too far)
  int flips_corrected = 0;    // ribbon orientations turned back (flip_correction)
  int residues_drawn = 0;
  int residues_skipped = 0;   // no usable backbone atom (or a run of one residue)
  Status status;              // ok, cancelled, or invalid_input (positions of the wrong length)
};

/// The cartoon of `mol` at `positions` (one per atom: frame 0 is mol.positions, a trajectory
/// frame otherwise; empty = mol.positions), coloured later by vertex_residue. Secondary structure
/// from `ss` (one per residue; empty = mol.residues[].ss). Never throws.
CartoonResult build_cartoon(const Molecule& mol, std::span<const glm::vec3> positions = {},
                            std::span<const SecondaryStructure> ss = {}, const CartoonParams& params = {},
                            Progress& progress = Progress::none());

/// The same over a topology built once for `mol` (build_cartoon_topology): what a trajectory layer
/// calls per frame. invalid_input when `topology` was built for a molecule of another size.
CartoonResult build_cartoon(const Molecule& mol, const CartoonTopology& topology, std::span<const glm::vec3> positions = {},
                            std::span<const SecondaryStructure> ss = {}, const CartoonParams& params = {},
                            Progress& progress = Progress::none());

/// The same into `result`, keeping the storage of its geometry: a trajectory layer calling this per
/// frame with the same result allocates nothing once the sizes settle (fresh storage costs more
/// than the geometry itself). Every field of `result` is overwritten.
void build_cartoon_into(CartoonResult& result, const Molecule& mol, const CartoonTopology& topology,
                        std::span<const glm::vec3> positions = {}, std::span<const SecondaryStructure> ss = {},
                        const CartoonParams& params = {}, Progress& progress = Progress::none());

}  // namespace tessera::mol
