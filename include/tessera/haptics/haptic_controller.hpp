#pragma once
// What the servo thread does each tick (docs/haptics.md): poll the device, turn its position into
// the scene, compute the force of the current mode, pass it through the passivity controller and
// the clamps, send it. The UI never calls into it: it publishes a HapticInput (lock-free) and reads
// a HapticOutput and the plot samples back. Safety holds here, not in the UI: a fault, an unplug,
// a path leaving the workspace or a released button zero the force on the tick it is seen.
//
// Grabbing (thesis §3.5.2): a press of button 0 is numbered; the UI picks the atom at the press
// point and publishes its TrackingTarget tagged with that number. Until it arrives, and for a
// static structure, the device is held at the press point; while the trajectory plays it is
// dragged along the atom's magnified path.
#include <cstdint>
#include <memory>

#include "tessera/core/bounds.hpp"
#include "tessera/core/params.hpp"
#include "tessera/haptics/device.hpp"
#include "tessera/haptics/passivity.hpp"
#include "tessera/haptics/triple_buffer.hpp"
#include "tessera/mol/haptics/proxy_contact.hpp"
#include "tessera/mol/haptics/tracking_target.hpp"

namespace tessera::haptics {

enum class HapticMode : std::uint8_t {
  track,  // a press grabs the nearest atom and follows it
  feel,   // the surface can be touched; a press grabs the atom touched
};
inline constexpr int haptic_mode_count = 2;
const char* to_string(HapticMode mode);

struct CouplingParams {
  HapticMode mode = HapticMode::track;
  double stiffness_n_per_mm = 0.8;      // spring between the device and the target
  double damping_n_s_per_mm = 0.01;     // on the velocity relative to the target
  double max_force_n = 3.0;             // also capped by the device's own maximum
  bool feedforward = true;              // add m a of the target (cubic paths; the device's mass)
  bool passivity = true;                // passivity observer + controller on
  double max_passivity_damping_n_s_per_mm = 0.05;  // the most damping it may add
  double max_target_speed_mm_s = 500.0;  // the target catches up no faster (a looped trajectory's jump back)
};

inline const FieldTable<CouplingParams> haptic_coupling_fields{"haptic_coupling", "Haptic coupling (servo loop)", {
    choice_field<&CouplingParams::mode>("mode", choices<HapticMode, haptic_mode_count, to_string>(),
                                        "track: a press grabs the nearest atom; feel: the surface is touchable"),
    field<&CouplingParams::stiffness_n_per_mm>("stiffness", range(0.0, 10.0), "N/mm", "spring between device and target"),
    field<&CouplingParams::damping_n_s_per_mm>("damping", range(0.0, 1.0), "N·s/mm", "damping of the velocity relative to the target"),
    field<&CouplingParams::max_force_n>("max_force", range(0.0, 50.0), "N", "force limit (the device's own limit applies too)"),
    field<&CouplingParams::feedforward>("feedforward", "", "push the device's own mass along the target's acceleration (cubic paths)"),
    field<&CouplingParams::passivity>("passivity", "", "passivity observer and controller (never hand the user energy the scene did not put in)"),
    field<&CouplingParams::max_passivity_damping_n_s_per_mm>("max_passivity_damping", range(0.0, 1.0), "N·s/mm",
                                                              "most damping the passivity controller may add"),
    field<&CouplingParams::max_target_speed_mm_s>("max_target_speed", range(1.0, 10000.0), "mm/s",
                                                  "the target moves no faster: a jump (the trajectory looping) is caught up smoothly"),
}};

/// Scene (Å) to device (mm): a uniform scale about two centres.
struct WorkspaceMap {
  glm::dvec3 scene_center_a{0.0};
  double mm_per_a = 1.0;
  glm::dvec3 device_center_mm{0.0};
  glm::dvec3 to_device(const glm::dvec3& a) const { return device_center_mm + mm_per_a * (a - scene_center_a); }
  glm::dvec3 to_scene(const glm::dvec3& mm) const { return scene_center_a + (mm - device_center_mm) / mm_per_a; }
};
/// The map that fits `scene` (Å) into the device workspace, using `fill` of its smallest side.
WorkspaceMap fit_workspace(const Bounds& scene, const DeviceCaps& caps, double fill = 0.8);

/// The trajectory's clock as the UI's player runs it: frame(t) = frame + fps (t - wall_s), clamped.
struct PlayClock {
  double frame = 0.0;      // frame shown at wall_s
  double wall_s = 0.0;     // steady_seconds() when published
  double fps = 0.0;        // frames per second; 0 while paused
  double last_frame = 0.0;
  double frame_at(double now_s) const;
};

struct HapticInput {
  CouplingParams coupling;
  WorkspaceMap map;
  PlayClock clock;
  std::shared_ptr<const mol::TrackingTarget> target;  // the grab for press `target_press`
  std::uint64_t target_press = 0;
  /// feel: the proxy solver over the surface as shown now. Once published the servo thread owns
  /// it (the UI builds a new one when the surface changes and never touches a published one).
  std::shared_ptr<mol::haptics::ProxyContact> contact;
};

struct HapticOutput {
  glm::dvec3 cursor_a{0.0};       // device position in the scene
  glm::dvec3 target_a{0.0};       // where the coupling pulls (grabbed)
  glm::dvec3 press_point_a{0.0};  // cursor at the last press
  glm::dvec3 proxy_a{0.0};        // feel: the god-object on the surface (= cursor when free)
  glm::dvec3 normal{0.0, 0.0, 1.0};
  std::uint32_t contact_atom = mol::haptics::no_atom;  // atom under the proxy (also the one a press grabs)
  std::uint32_t press_atom = mol::haptics::no_atom;    // contact_atom at the last press
  bool in_contact = false, sticking = false;
  glm::dvec3 force_n{0.0};        // sent this tick
  double tracking_error_a = 0.0;  // |cursor - target| while grabbed, Å in the magnified space
  double frame = 0.0;             // trajectory frame the target was taken at
  double passivity_energy_j = 0.0;
  std::uint64_t press = 0;        // presses so far; the UI answers the newest
  bool pressed = false, grabbed = false, connected = true;
  std::uint64_t faults = 0;       // faults seen so far
  char fault[160] = {};           // the latest, NUL-terminated
};

struct HapticSample {
  float t_s = 0, force_n = 0, error_a = 0;
};

class HapticController {
 public:
  explicit HapticController(std::unique_ptr<Device> device);

  /// Servo thread: one tick at steady time now_s, dt_s after the previous one.
  void tick(double now_s, double dt_s);

  TripleBuffer<HapticInput>& input() { return input_; }     // UI writes
  TripleBuffer<HapticOutput>& output() { return output_; }  // UI reads
  SampleRing<HapticSample, 4096>& samples() { return samples_; }
  Device& device() { return *device_; }  // servo thread, or while the loop is stopped

  // Servo-side totals (read after the loop stopped).
  double max_force_n() const { return max_force_n_; }
  double max_tracking_error_a() const { return max_error_a_; }
  const PassivityController& passivity() const { return passivity_; }

 private:
  void fault(HapticOutput& out, const char* why);
  glm::dvec3 contact_force(const HapticInput& in, const DeviceState& s, HapticOutput& out, double dt_s);
  glm::dvec3 coupling_force(const HapticInput& in, const glm::dvec3& target_mm, const glm::dvec3& target_v_mm_s,
                            const glm::dvec3& target_a_mm_s2, const DeviceState& s, double dt_s);

  std::unique_ptr<Device> device_;
  TripleBuffer<HapticInput> input_;
  TripleBuffer<HapticOutput> output_;
  SampleRing<HapticSample, 4096> samples_;
  PassivityController passivity_;
  glm::dvec3 last_force_n_{0.0};
  glm::dvec3 last_feedforward_n_{0.0};  // the part of last_force_n_ the trajectory drives (input, not rendering)
  glm::dvec3 slewed_target_mm_{0.0};
  glm::dvec3 press_point_a_{0.0};
  std::shared_ptr<mol::haptics::ProxyContact> contact_;  // the one in use (servo-owned)
  std::uint32_t contact_atom_ = mol::haptics::no_atom, press_atom_ = mol::haptics::no_atom;
  bool was_touching_ = false;
  std::uint64_t press_ = 0, faults_ = 0;
  bool was_pressed_ = false, was_grabbing_ = false, latched_fault_ = false;
  double max_force_n_ = 0.0, max_error_a_ = 0.0;
  char fault_text_[160] = {};
};

}  // namespace tessera::haptics
