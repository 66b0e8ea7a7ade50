#pragma once
// The haptics layer's own settings (docs/haptics.md): what the stylus touches, how it is drawn,
// which device drives it and which per-atom value is felt. The servo loop's tables
// (haptic_coupling, haptic_tracking, haptic_contact, haptic_charge, virtual_hand) are saved
// beside these, each as an object of its own in the layer's entry (their keys overlap).
#include <string>

#include "tessera/core/color.hpp"
#include "tessera/core/params.hpp"
#include "tessera/mol/haptics/property_force_law.hpp"

namespace tessera::app {

enum class HapticSurface : std::uint8_t { vdw, ses };
inline constexpr int haptic_surface_count = 2;
const char* to_string(HapticSurface s);

/// Which per-atom value the property law reads (none: no law).
enum class HapticProperty : std::uint8_t { none, charge, b_factor, per_atom };
inline constexpr int haptic_property_count = 4;
const char* to_string(HapticProperty p);

inline constexpr int property_channel_count = 4;

struct HapticsRepresentation {
  HapticSurface surface = HapticSurface::ses;  // what feel mode touches
  double probe_radius = 1.4;                   // Å, SES probe
  std::string selection = "protein";           // atoms that can be touched and grabbed
  std::string device = "virtual";              // "virtual" or a hidapi path (Devices list)
  double stylus_radius = 0.6;                  // Å, the drawn stylus sphere
  Rgba stylus_color = pack_rgba(255, 140, 0);
  Rgba contact_color = pack_rgba(220, 20, 60);
  HapticProperty property = HapticProperty::none;
  mol::haptics::PropertyChannel channel = mol::haptics::PropertyChannel::friction;
  double property_lo = 0.0, property_hi = 1.0;  // value window mapped to 0..1
  double property_gain = 0.5;                   // channel units (friction coefficient, N, ...)
  bool mouse_drives_stylus = true;              // virtual device: the mouse over the view moves the hand
  bool visible = true;
};

inline const FieldTable<HapticsRepresentation> haptics_representation_fields{
    "haptics_representation", "The haptics layer of a molecule document (session `representations[]` with type \"haptics\")", {
    choice_field<&HapticsRepresentation::surface>("surface", choices<HapticSurface, haptic_surface_count, to_string>(),
                                                  "feel mode touches the van der Waals or the solvent excluded surface"),
    field<&HapticsRepresentation::probe_radius>("probe_radius", range(0.5, 5.0), "Å", "SES probe radius"),
    field<&HapticsRepresentation::selection>("selection", "", "atoms that can be touched and grabbed (docs/selection.md)"),
    field<&HapticsRepresentation::device>("device", "", "\"virtual\" or the hidapi path of a device"),
    field<&HapticsRepresentation::stylus_radius>("stylus_radius", range(0.05, 5.0), "Å", "drawn size of the stylus"),
    color_field<&HapticsRepresentation::stylus_color>("stylus_color", "colour of the stylus sphere"),
    color_field<&HapticsRepresentation::contact_color>("contact_color", "colour of the contact point"),
    choice_field<&HapticsRepresentation::property>("property", choices<HapticProperty, haptic_property_count, to_string>(),
                                                   "per-atom value felt on the surface"),
    choice_field<&HapticsRepresentation::channel>("channel", choices<mol::haptics::PropertyChannel, property_channel_count, mol::haptics::to_string>(),
                                                  "how the value is felt"),
    field<&HapticsRepresentation::property_lo>("property_lo", range(-1e6, 1e6), "", "value mapped to 0"),
    field<&HapticsRepresentation::property_hi>("property_hi", range(-1e6, 1e6), "", "value mapped to 1"),
    field<&HapticsRepresentation::property_gain>("property_gain", range(-100.0, 100.0), "", "strength at value hi (channel units)"),
    field<&HapticsRepresentation::mouse_drives_stylus>("mouse_drives_stylus", "", "virtual device: the mouse over the view moves the hand"),
    field<&HapticsRepresentation::visible>("visible", "", "drawn"),
}};

}  // namespace tessera::app
