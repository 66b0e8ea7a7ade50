#pragma once
// The SES layer's own settings (selection, colours, cavities, trajectory motion threshold) and
// their field table; the probe radius is mol::ReducedSurfaceParams (mol/surface/reduced_surface.hpp).
// Both tables write their keys flat into the layer's `representations[]` entry.
#include <string>

#include "tessera/core/color.hpp"
#include "tessera/core/params.hpp"
#include "tessera/mol/structure/color_scheme.hpp"

namespace tessera::app {

struct SesRepresentation {
  std::string selection = "not water and not ion";  // atoms the surface is built on (docs/selection.md)
  mol::ColorScheme color = mol::ColorScheme::element;
  Rgba uniform_color = pack_rgba(200, 200, 200);
  bool show_cavities = false;      // draw the surfaces of internal cavities too (outer surfaces always)
  float motion_threshold = 0.0f;   // Å: per trajectory frame, atoms that moved less keep their old position (0 = exact)
  bool visible = true;
};

inline const FieldTable<SesRepresentation> ses_representation_fields{
    "ses_representation", "The solvent excluded surface layer of a molecule document (session `representations[]` with type \"ses\"; probe: table reduced_surface)", {
    field<&SesRepresentation::selection>("selection", "", "atoms the surface is built on (docs/selection.md)"),
    choice_field<&SesRepresentation::color>("color", choices<mol::ColorScheme, mol::color_scheme_count, mol::to_string>(),
                                            "colour scheme of the atoms, blended across tori and concave triangles"),
    color_field<&SesRepresentation::uniform_color>("uniform_color", "colour of the \"uniform\" scheme"),
    field<&SesRepresentation::show_cavities>("show_cavities", "", "also draw the surfaces of internal cavities"),
    field<&SesRepresentation::motion_threshold>("motion_threshold", range(0.0, 10.0), "Å",
                                                "trajectory: atoms moving less than this since the surface was built count as still (0 = exact)"),
    field<&SesRepresentation::visible>("visible", "", "drawn"),
}};

}  // namespace tessera::app
