#pragma once
// The cartoon layer's own settings (colours, secondary structure per frame) and their field table;
// the geometry's settings are mol::CartoonParams (mol/cartoon/cartoon.hpp). Both tables write
// their keys flat into the layer's `representations[]` entry.
#include "tessera/core/color.hpp"
#include "tessera/core/params.hpp"

namespace tessera::app {

/// What a cartoon residue's colour comes from.
enum class CartoonColorBy { secondary_structure, rainbow, chain, residue_type, b_factor, per_atom, uniform };
inline constexpr int cartoon_color_by_count = 7;

const char* to_string(CartoonColorBy c);

struct CartoonRepresentation {
  CartoonColorBy color = CartoonColorBy::secondary_structure;
  Rgba helix_color = pack_rgba(220, 40, 40);    // red
  Rgba sheet_color = pack_rgba(40, 90, 230);    // blue
  Rgba turn_color = pack_rgba(240, 200, 0);     // yellow
  Rgba coil_color = pack_rgba(170, 170, 170);   // grey
  Rgba uniform_color = pack_rgba(200, 200, 200);
  bool recompute_per_frame = false;             // DSSP on each trajectory frame (cached per frame); off: the file's / first frame's
  bool visible = true;
};

inline const FieldTable<CartoonRepresentation> cartoon_representation_fields{
    "cartoon_representation", "The cartoon layer of a molecule document (session `representations[]` with type \"cartoon\"; geometry keys: table cartoon)", {
    choice_field<&CartoonRepresentation::color>("color", choices<CartoonColorBy, cartoon_color_by_count, to_string>(),
                                                "colour by: secondary structure, rainbow along each chain, chain, residue type, B-factor, per-atom values (RMSF) averaged per residue, uniform"),
    color_field<&CartoonRepresentation::helix_color>("helix_color", "helices, colour by secondary structure"),
    color_field<&CartoonRepresentation::sheet_color>("sheet_color", "strands, colour by secondary structure"),
    color_field<&CartoonRepresentation::turn_color>("turn_color", "turns, colour by secondary structure"),
    color_field<&CartoonRepresentation::coil_color>("coil_color", "coil, colour by secondary structure"),
    color_field<&CartoonRepresentation::uniform_color>("uniform_color", "colour of the \"uniform\" scheme"),
    field<&CartoonRepresentation::recompute_per_frame>("recompute_per_frame", "", "secondary structure by DSSP on every trajectory frame (cached per frame); off: from the file or the first frame"),
    field<&CartoonRepresentation::visible>("visible", "", "drawn"),
}};

}  // namespace tessera::app
