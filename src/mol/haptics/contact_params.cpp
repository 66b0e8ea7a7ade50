#include "tessera/mol/haptics/contact_params.hpp"

namespace tessera::mol::haptics {

FrictionPair element_friction(const HapticContactParams& p, int atomic_number) {
  switch (atomic_number) {
    case 1: return {p.mu_s_hydrogen, p.mu_d_hydrogen};
    case 6: return {p.mu_s_carbon, p.mu_d_carbon};
    case 7: return {p.mu_s_nitrogen, p.mu_d_nitrogen};
    case 8: return {p.mu_s_oxygen, p.mu_d_oxygen};
    case 16: return {p.mu_s_sulfur, p.mu_d_sulfur};
    default: return {p.mu_s_other, p.mu_d_other};
  }
}

}  // namespace tessera::mol::haptics
