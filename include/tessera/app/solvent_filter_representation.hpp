#pragma once
// The solvent filter layer's settings (thesis §3.6.1, docs/solvent_filters.md): which criteria are
// on and their intervals, how they combine, and how the passing molecules are coloured. The layer
// turns them into mol::SolventFilterParams and re-evaluates them on every frame it draws.
#include <string>

#include "tessera/core/color.hpp"
#include "tessera/core/params.hpp"
#include "tessera/mol/solvent/filters.hpp"

namespace tessera::app {

/// two_colour: the molecules below `split` in the colour value get `low_color`, the others
/// `high_color` (charge: negative / positive); gradient: blue-white-red over [gradient_lo,
/// gradient_hi] (both 0: the range of the passing molecules in this frame); uniform: `low_color`.
enum class FilterColoring { uniform, two_colour, gradient, element };
inline constexpr int filter_coloring_count = 4;
const char* to_string(FilterColoring c);

enum class FilterJoin { all_of, any_of };  // mol::FilterCombine under the names a user reads
inline constexpr int filter_join_count = 2;
const char* to_string(FilterJoin c);

inline constexpr int filter_criterion_count = 5;  // mol::FilterCriterion: none, radius, charge, distance, speed

struct SolventFilterRepresentation {
  bool use_radius = false;
  float radius_lo = 0.0f, radius_hi = 2.0f;        // Å, molecule radius
  bool use_charge = false;
  float charge_lo = -5.0f, charge_hi = 5.0f;       // e, net charge (PQR/PSF only)
  bool use_distance = true;
  float distance = 3.0f;                           // Å, max distance to the protein's vdW surface
  bool use_speed = false;
  float speed_lo = 0.0f, speed_hi = 5.0f;          // Å/ps, between consecutive frames
  FilterJoin combine = FilterJoin::all_of;
  std::string selection;                           // "" = none; else ANDed (docs/selection.md)
  bool include_ions = true;
  FilterColoring coloring = FilterColoring::gradient;
  mol::FilterCriterion colour_by = mol::FilterCriterion::none;  // none: the first active criterion
  float split = 0.0f;                              // two_colour: boundary in the colour value
  float gradient_lo = 0.0f, gradient_hi = 0.0f;    // gradient range (both 0: automatic)
  Rgba low_color = pack_rgba(220, 60, 50), high_color = pack_rgba(40, 110, 230);
  float radius_scale = 1.0f;                       // spheres, times the vdW radius
  bool beside_protein = true;                      // periodic cell: draw each molecule at its image next to the protein
  bool visible = true;
};

inline const FieldTable<SolventFilterRepresentation> solvent_filter_representation_fields{
    "solvent_filter_representation",
    "The solvent filter layer of a molecule document (session `representations[]` with type \"solvent_filter\"; thesis §3.6.1)", {
    field<&SolventFilterRepresentation::use_radius>("use_radius", "", "filter by molecule radius"),
    field<&SolventFilterRepresentation::radius_lo>("radius_lo", range(0.0, 100.0), "Å", "smallest molecule radius kept"),
    field<&SolventFilterRepresentation::radius_hi>("radius_hi", range(0.0, 100.0), "Å", "largest molecule radius kept"),
    field<&SolventFilterRepresentation::use_charge>("use_charge", "", "filter by net charge (PQR/PSF charges)"),
    field<&SolventFilterRepresentation::charge_lo>("charge_lo", range(-100.0, 100.0), "e", "smallest net charge kept"),
    field<&SolventFilterRepresentation::charge_hi>("charge_hi", range(-100.0, 100.0), "e", "largest net charge kept"),
    field<&SolventFilterRepresentation::use_distance>("use_distance", "", "filter by distance to the protein surface"),
    field<&SolventFilterRepresentation::distance>("distance", range(0.0, 30.0), "Å", "largest distance to the protein's vdW surface kept"),
    field<&SolventFilterRepresentation::use_speed>("use_speed", "", "filter by speed between consecutive frames"),
    field<&SolventFilterRepresentation::speed_lo>("speed_lo", range(0.0, 1000.0), "Å/ps", "slowest molecule kept"),
    field<&SolventFilterRepresentation::speed_hi>("speed_hi", range(0.0, 1000.0), "Å/ps", "fastest molecule kept"),
    choice_field<&SolventFilterRepresentation::combine>("combine", choices<FilterJoin, filter_join_count, to_string>(),
                                                       "all_of (and) or any_of (or) over the active criteria"),
    field<&SolventFilterRepresentation::selection>("selection", "", "molecules must also have an atom in this selection (\"\" = none)"),
    field<&SolventFilterRepresentation::include_ions>("include_ions", "", "ions count as solvent molecules"),
    choice_field<&SolventFilterRepresentation::coloring>("coloring", choices<FilterColoring, filter_coloring_count, to_string>(),
                                                        "colouring of the passing molecules"),
    choice_field<&SolventFilterRepresentation::colour_by>("colour_by", choices<mol::FilterCriterion, filter_criterion_count, mol::to_string>(),
                                                         "the criterion whose value colours (none: the first active)"),
    field<&SolventFilterRepresentation::split>("split", range(-1000.0, 1000.0), "", "two_colour: boundary in the colour value"),
    field<&SolventFilterRepresentation::gradient_lo>("gradient_lo", range(-1000.0, 1000.0), "", "gradient: value at blue (both 0: automatic)"),
    field<&SolventFilterRepresentation::gradient_hi>("gradient_hi", range(-1000.0, 1000.0), "", "gradient: value at red (both 0: automatic)"),
    color_field<&SolventFilterRepresentation::low_color>("low_color", "two_colour: below the split; uniform: the colour"),
    color_field<&SolventFilterRepresentation::high_color>("high_color", "two_colour: at or above the split"),
    field<&SolventFilterRepresentation::radius_scale>("radius_scale", range(0.05, 5.0), "", "sphere radius, times the van der Waals radius"),
    field<&SolventFilterRepresentation::beside_protein>("beside_protein", "",
                                                        "periodic cell: draw each molecule at its image next to the protein, not where the file wrapped it"),
    field<&SolventFilterRepresentation::visible>("visible", "", "drawn"),
}};

/// The library's parameters for these settings (no criterion on: every solvent molecule passes).
mol::SolventFilterParams to_filter_params(const SolventFilterRepresentation& rep);

}  // namespace tessera::app
