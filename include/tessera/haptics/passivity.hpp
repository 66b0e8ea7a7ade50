#pragma once
// Time-domain passivity observer and controller (Hannaford and Ryu 2002) for the force the servo
// sends. A spring rendered through a sampled, zero-order-held force can hand the user more energy
// than it took: stiff contacts buzz and a grab can run away. The observer books every tick
//   E += f_prev . d_anchor  -  f_prev . d_device  -  (S_now - S_prev)
// (energy fed in by the anchor's motion, the trajectory target or the proxy, minus energy given to
// the hand, minus what the coupling now stores); a negative tick means the rendering created
// energy, and the controller adds just enough damping on the device velocity to dissipate it next
// tick. Unlike the classic observer, dissipation is not banked: energy the coupling's damping
// took out earlier cannot pay for energy a stiff contact creates later (that reserve is what lets
// a classic observer release a burst after a long damped grab). With the anchor still, what the
// hand can gain is bounded by one tick's worth.
#include <algorithm>

#include <glm/glm.hpp>

namespace tessera::haptics {

class PassivityController {
 public:
  /// Forget the history (a new grab or contact): the stored energy is booked from the next tick.
  void reset() {
    energy_j_ = deficit_j_ = min_deficit_j_ = 0.0;
    primed_ = false;
  }
  /// Once a tick, after the device moved: f_prev is the force held over the last period (N),
  /// device and anchor positions in m, stored_j the coupling's stored energy now (J).
  void observe(const glm::dvec3& f_prev, const glm::dvec3& device_m, const glm::dvec3& anchor_m, double stored_j) {
    if (primed_) {
      const double e = glm::dot(f_prev, anchor_m - anchor_prev_) - glm::dot(f_prev, device_m - device_prev_) - (stored_j - stored_prev_);
      energy_j_ += e;
      deficit_j_ = std::min(0.0, deficit_j_ + e);
      min_deficit_j_ = std::min(min_deficit_j_, deficit_j_);
    }
    primed_ = true;
    device_prev_ = device_m;
    anchor_prev_ = anchor_m;
    stored_prev_ = stored_j;
  }
  /// The force to send: f minus the damping the deficit asks for (at most max_damping, N s/m).
  glm::dvec3 correct(const glm::dvec3& f, const glm::dvec3& velocity_m_s, double dt_s, double max_damping) const {
    const double v2 = glm::dot(velocity_m_s, velocity_m_s);
    if (deficit_j_ >= 0.0 || v2 < 1e-12 || dt_s <= 0.0) return f;
    const double alpha = std::min(-deficit_j_ / (dt_s * v2), max_damping);
    return f - alpha * velocity_m_s;
  }
  double energy_j() const { return energy_j_; }            // net since reset: > 0 dissipated
  double deficit_j() const { return deficit_j_; }          // energy created and not yet taken out (<= 0)
  double min_deficit_j() const { return min_deficit_j_; }  // the worst deficit seen since reset

 private:
  double energy_j_ = 0.0, deficit_j_ = 0.0, min_deficit_j_ = 0.0, stored_prev_ = 0.0;
  glm::dvec3 device_prev_{0.0}, anchor_prev_{0.0};
  bool primed_ = false;
};

}  // namespace tessera::haptics
