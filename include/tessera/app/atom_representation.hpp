#pragma once
// One atom representation of a molecule (style, selection, colours, radii) and its field table:
// the session keys, panel widgets and docs/parameters.md rows all come from atom_representation_fields.
#include <string>

#include "tessera/core/color.hpp"
#include "tessera/core/params.hpp"
#include "tessera/mol/structure/color_scheme.hpp"

namespace tessera::app {

enum class AtomStyle { spacefill, sas, stick, ball_and_stick, lines };
inline constexpr int atom_style_count = 5;

const char* to_string(AtomStyle s);

struct AtomRepresentation {
  AtomStyle style = AtomStyle::spacefill;
  std::string selection = "all";               // selection language (docs/selection.md)
  mol::ColorScheme color = mol::ColorScheme::element;
  Rgba uniform_color = pack_rgba(200, 200, 200);  // for color == uniform
  float radius_scale = 1.0f;                   // times the van der Waals radius
  float probe_radius = 1.4f;                   // Å, SAS spheres: radius + probe
  float bond_radius = 0.2f;                    // Å, stick and ball-and-stick bonds
  float ball_scale = 0.25f;                    // ball-and-stick: ball radius = ball_scale * vdW
  bool visible = true;
};

inline const FieldTable<AtomRepresentation> atom_representation_fields{
    "atom_representation", "An atom representation of a molecule document (session `representations[]`)", {
    choice_field<&AtomRepresentation::style>("type", choices<AtomStyle, atom_style_count, to_string>(), "drawing style"),
    field<&AtomRepresentation::selection>("selection", "", "atoms drawn (docs/selection.md); \"all\" for every atom"),
    choice_field<&AtomRepresentation::color>("color", choices<mol::ColorScheme, mol::color_scheme_count, mol::to_string>(),
                                             "colour scheme"),
    color_field<&AtomRepresentation::uniform_color>("uniform_color", "colour of the \"uniform\" scheme"),
    field<&AtomRepresentation::radius_scale>("radius_scale", range(0.01, 10.0), "", "sphere radius, times the van der Waals radius"),
    field<&AtomRepresentation::probe_radius>("probe_radius", range(0.0, 10.0), "Å", "SAS: sphere radius is vdW + probe"),
    field<&AtomRepresentation::bond_radius>("bond_radius", range(0.01, 5.0), "Å", "stick and ball-and-stick bond radius"),
    field<&AtomRepresentation::ball_scale>("ball_scale", range(0.01, 10.0), "", "ball-and-stick: ball radius, times vdW"),
    field<&AtomRepresentation::visible>("visible", "", "drawn"),
}};

}  // namespace tessera::app
