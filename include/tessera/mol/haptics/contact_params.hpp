#pragma once
// Parameters of the haptic surface feel (docs/haptics.md "Surface feel"), declared once as field tables.
// Force units: the proxy couples to the device through a spring, force = stiffness × (proxy −
// device), with the displacement in scene Å and the stiffness in N per scene Å; the servo loop maps
// device mm to Å and clamps to the device's own limits outside this code.
//
// Friction by atom type (thesis §3.5.2: "friction based on the type of the atom that contributed
// to the surface patch"): a perceptual code, not tribology. The values are spread so that
// neighbouring elements differ by well over the ~20 % just-noticeable difference for sliding
// friction, ordered by polarity so that polar O/N patches feel grippy, the carbon backbone
// neutral, sulfur and hydrogen slick, and every dynamic coefficient is ~2/3 of its static one so
// that starting to slide is felt as a small release.
#include <cstdint>

#include "tessera/core/params.hpp"

namespace tessera::mol::haptics {

struct FrictionPair {
  double static_mu = 0.0;   // tangential / normal force that breaks stiction
  double dynamic_mu = 0.0;  // tangential / normal force while sliding
};

struct HapticContactParams {
  double stiffness = 0.5;        // N/Å: spring between proxy and device
  double proxy_radius = 0.0;     // Å: stylus sphere; 0 = point contact
  int iterations = 6;            // constrained moves per servo step
  double max_step = 0.5;         // Å: longest move along a non-convex surface (SES) per iteration
  bool friction = true;          // use the friction cone at all
  double friction_scale = 1.0;   // multiplies every per-element coefficient
  double mu_s_carbon = 0.30, mu_d_carbon = 0.20;
  double mu_s_nitrogen = 0.50, mu_d_nitrogen = 0.33;
  double mu_s_oxygen = 0.70, mu_d_oxygen = 0.47;
  double mu_s_sulfur = 0.15, mu_d_sulfur = 0.10;
  double mu_s_hydrogen = 0.08, mu_d_hydrogen = 0.05;
  double mu_s_other = 0.40, mu_d_other = 0.27;
};

/// Per-element coefficients (atomic number; 0 = unknown counts as "other"), before friction_scale.
FrictionPair element_friction(const HapticContactParams& p, int atomic_number);

inline const FieldTable<HapticContactParams> haptic_contact_fields{"haptic_contact", "Haptic surface contact (god-object proxy; thesis §3.5.2)", {
    field<&HapticContactParams::stiffness>("stiffness", range(0.0, 100.0), "N/Å", "spring between proxy and device: force = k (proxy − device)"),
    field<&HapticContactParams::proxy_radius>("proxy_radius", range(0.0, 5.0), "Å", "stylus sphere radius; 0 = point contact"),
    field<&HapticContactParams::iterations>("iterations", range(1, 32), "", "constrained proxy moves per servo step"),
    field<&HapticContactParams::max_step>("max_step", range(0.01, 2.0), "Å", "longest proxy move per iteration on the SES (keeps it on its local patch)"),
    field<&HapticContactParams::friction>("friction", "", "friction cone on the proxy (stick / slide)"),
    field<&HapticContactParams::friction_scale>("friction_scale", range(0.0, 10.0), "", "multiplies every per-element coefficient"),
    field<&HapticContactParams::mu_s_carbon>("mu_s_carbon", range(0.0, 5.0), "", "static friction on carbon"),
    field<&HapticContactParams::mu_d_carbon>("mu_d_carbon", range(0.0, 5.0), "", "dynamic friction on carbon"),
    field<&HapticContactParams::mu_s_nitrogen>("mu_s_nitrogen", range(0.0, 5.0), "", "static friction on nitrogen"),
    field<&HapticContactParams::mu_d_nitrogen>("mu_d_nitrogen", range(0.0, 5.0), "", "dynamic friction on nitrogen"),
    field<&HapticContactParams::mu_s_oxygen>("mu_s_oxygen", range(0.0, 5.0), "", "static friction on oxygen"),
    field<&HapticContactParams::mu_d_oxygen>("mu_d_oxygen", range(0.0, 5.0), "", "dynamic friction on oxygen"),
    field<&HapticContactParams::mu_s_sulfur>("mu_s_sulfur", range(0.0, 5.0), "", "static friction on sulfur"),
    field<&HapticContactParams::mu_d_sulfur>("mu_d_sulfur", range(0.0, 5.0), "", "dynamic friction on sulfur"),
    field<&HapticContactParams::mu_s_hydrogen>("mu_s_hydrogen", range(0.0, 5.0), "", "static friction on hydrogen"),
    field<&HapticContactParams::mu_d_hydrogen>("mu_d_hydrogen", range(0.0, 5.0), "", "dynamic friction on hydrogen"),
    field<&HapticContactParams::mu_s_other>("mu_s_other", range(0.0, 5.0), "", "static friction on any other element"),
    field<&HapticContactParams::mu_d_other>("mu_d_other", range(0.0, 5.0), "", "dynamic friction on any other element"),
}};

/// The charge law (thesis §3.5.2): the cursor carries a charge; touching an atom of the opposite
/// sign is sticky (friction × stickiness, and an optional attraction towards the surface within
/// range), of the same sign repels along the surface normal with min(gain |q_a q_c|, max_force).
struct HapticChargeParams {
  double cursor_charge = 0.0;    // e; 0 = the charge law is off
  double stickiness = 3.0;       // friction multiplier on opposite charges
  double repulsion_gain = 1.0;   // N/e²: same-sign push along the normal
  double attraction_gain = 0.0;  // N/e²: opposite-sign pull towards the surface; 0 = off
  double max_force = 1.5;        // N: clamp of either
  double range = 1.0;            // Å: device within this of the surface (or in contact)
};

inline const FieldTable<HapticChargeParams> haptic_charge_fields{"haptic_charge", "Haptic charge law (sticky / repel; thesis §3.5.2)", {
    field<&HapticChargeParams::cursor_charge>("cursor_charge", range(-2.0, 2.0), "e", "charge of the cursor; 0 = off"),
    field<&HapticChargeParams::stickiness>("stickiness", range(1.0, 20.0), "", "friction multiplier on atoms of the opposite sign"),
    field<&HapticChargeParams::repulsion_gain>("repulsion_gain", range(0.0, 20.0), "N/e²", "same sign: push along the normal, gain × |q_atom q_cursor|"),
    field<&HapticChargeParams::attraction_gain>("attraction_gain", range(0.0, 20.0), "N/e²", "opposite sign: pull towards the surface; 0 = off"),
    field<&HapticChargeParams::max_force>("max_force", range(0.0, 10.0), "N", "clamp of the repulsion and attraction"),
    field<&HapticChargeParams::range>("range", range(0.0, 5.0), "Å", "the law acts when the device is within this of the surface"),
}};

}  // namespace tessera::mol::haptics
