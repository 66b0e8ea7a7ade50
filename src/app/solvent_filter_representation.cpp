#include "tessera/app/solvent_filter_representation.hpp"

namespace tessera::app {

const char* to_string(FilterColoring c) {
  switch (c) {
    case FilterColoring::uniform: return "uniform";
    case FilterColoring::two_colour: return "two_colour";
    case FilterColoring::gradient: return "gradient";
    case FilterColoring::element: return "element";
  }
  return "?";
}

const char* to_string(FilterJoin c) { return c == FilterJoin::all_of ? "all_of" : "any_of"; }

mol::SolventFilterParams to_filter_params(const SolventFilterRepresentation& rep) {
  mol::SolventFilterParams p;
  if (rep.use_radius) p.radius = mol::FilterInterval{rep.radius_lo, rep.radius_hi};
  if (rep.use_charge) p.charge = mol::FilterInterval{rep.charge_lo, rep.charge_hi};
  if (rep.use_distance) p.distance = rep.distance;
  if (rep.use_speed) p.speed = mol::FilterInterval{rep.speed_lo, rep.speed_hi};
  p.combine = rep.combine == FilterJoin::all_of ? mol::FilterCombine::all_of : mol::FilterCombine::any_of;
  p.selection = rep.selection;
  p.include_ions = rep.include_ions;
  p.colour_by = rep.colour_by;
  return p;
}

}  // namespace tessera::app
