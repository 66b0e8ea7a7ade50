#pragma once
// The haptics layer of a molecule document (thesis §3.5, docs/haptics.md): the stylus drawn as a
// small sphere with its contact point on the surface, and, once started, the 1 kHz servo loop that
// drives a device. The layer is the UI side of the hand-over: each frame() it publishes what the
// servo needs (the workspace map, the trajectory clock, the surface, the grab) and takes back what
// it did (stylus, contact, force, tracking error, faults, plot samples). A press is answered here:
// the atom under the stylus (feel) or nearest it (track) is grabbed, its path read on a thread of
// its own while the device holds still.
//
// Without a running device (headless, sessions, golden images) the stylus sits where the session
// puts it and its contact point is found by the same proxy solver, synchronously.
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tessera/app/haptics_representation.hpp"
#include "tessera/app/layer.hpp"
#include "tessera/haptics/haptic_controller.hpp"
#include "tessera/haptics/servo_loop.hpp"
#include "tessera/haptics/virtual_device.hpp"
#include "tessera/mol/haptics/atom_path.hpp"
#include "tessera/mol/haptics/contact_surface.hpp"
#include "tessera/mol/haptics/proxy_contact.hpp"

namespace tessera::app {

class MoleculeDocument;

/// What the panel shows; refreshed by frame().
struct HapticsStatus {
  bool running = false;
  std::string device;                 // name of the device driven
  haptics::ServoStats servo;          // rate, jitter
  glm::dvec3 stylus{0.0}, proxy{0.0}, target{0.0};  // scene, Å (proxy: the stylus sphere's centre on the surface)
  glm::dvec3 normal{0.0, 0.0, 1.0};                  // surface normal at the contact
  bool in_contact = false, grabbed = false, pressed = false, path_loading = false;
  std::uint32_t contact_atom = mol::haptics::no_atom, grabbed_atom = mol::haptics::no_atom;
  double force_n = 0.0, tracking_error_a = 0.0;
  std::uint64_t faults = 0;
  std::string fault;                  // the latest fault, "" when none
  std::string message;                // what the last press did ("grabbed SER 70 OG", "nothing to grab")
};

/// Rolling plot of the last seconds of servo samples, decimated for the panel.
struct HapticsPlot {
  std::vector<float> t_s, force_n, error_a;
  static constexpr std::size_t capacity = 600;  // 6 s at one point per 10 ms
};

class HapticsLayer final : public Layer {
 public:
  explicit HapticsLayer(MoleculeDocument& doc);
  ~HapticsLayer() override;
  std::string label() const override;
  nlohmann::json settings() const override;
  void apply_settings(const nlohmann::json& s) override;

  HapticsRepresentation& representation() { return rep_; }
  haptics::CouplingParams& coupling() { return coupling_; }
  mol::TrackingParams& tracking() { return tracking_; }
  mol::haptics::HapticContactParams& contact() { return contact_; }
  mol::haptics::HapticChargeParams& charge() { return charge_; }
  haptics::VirtualHandParams& hand() { return hand_; }

  /// Starts the servo loop on `device`, or (null) on the one representation().device names
  /// ("virtual", or a hidapi path). Throws tessera::Error when it cannot be opened.
  void start(std::unique_ptr<haptics::Device> device = nullptr);
  void stop();
  bool running() const { return controller_ != nullptr; }
  /// UI thread, once per frame (and once before a headless render).
  void frame(double now_s);
  const HapticsStatus& status() const { return status_; }
  /// Lines for the workbench log since the last call (start, grab, release, faults, stop).
  std::vector<std::string> take_log() { return std::exchange(log_, {}); }
  const HapticsPlot& plot() const { return plot_; }

  /// The stylus, scene Å: moves the virtual hand while running, else the drawn stylus.
  void set_stylus(const glm::dvec3& scene);
  glm::dvec3 stylus() const { return running() ? status_.stylus : stylus_; }
  /// The virtual device's button (grab); ignored for other devices, whose own button counts.
  void set_button(bool down);
  haptics::VirtualDevice* virtual_device() { return virtual_; }
  /// Waits for a grab's path to be read (tests and scripted runs).
  void wait_for_grab();

 protected:
  std::uint64_t source_revision() const override;
  void build(LayerBatches& out) override;

 private:
  std::vector<glm::dvec4> touch_atoms(std::vector<std::uint32_t>& index) const;
  /// What a contact solver is built from, copied on the UI thread (the surface as shown now).
  struct ContactInputs {
    std::vector<glm::dvec4> atoms;       // touchable atoms: centre, vdW radius (Å)
    std::vector<std::uint32_t> index;    // surface atom -> document atom
    std::vector<std::uint8_t> elements;
    std::vector<double> charges;
    std::optional<mol::haptics::PropertyForceLaw> law;
    bool ses = true;
    double probe_radius = 1.4;
    mol::haptics::HapticContactParams contact;
    mol::haptics::HapticChargeParams charge;
  };
  ContactInputs contact_inputs() const;
  /// The solver over those inputs, on any thread (TEM-1's SES: ~45 ms, so a job while running). It
  /// shares ownership of its surface, so whichever thread drops the last reference frees both.
  static std::shared_ptr<mol::haptics::ProxyContact> build_contact(const ContactInputs& inputs);
  struct BuiltContact {
    std::shared_ptr<mol::haptics::ProxyContact> solver;
    std::vector<std::uint32_t> index;
  };
  std::uint64_t surface_key() const;
  void publish(double now_s);
  void answer_press(const haptics::HapticOutput& out);
  void headless_contact();

  MoleculeDocument& doc_;
  HapticsRepresentation rep_;
  haptics::CouplingParams coupling_;
  mol::TrackingParams tracking_;
  mol::haptics::HapticContactParams contact_;
  mol::haptics::HapticChargeParams charge_;
  haptics::VirtualHandParams hand_;
  glm::dvec3 stylus_{0.0};
  bool stylus_set_ = false;

  // Running: the servo and what was handed to it.
  std::unique_ptr<haptics::HapticController> controller_;
  haptics::ServoLoop loop_;
  haptics::VirtualDevice* virtual_ = nullptr;
  haptics::WorkspaceMap map_;
  std::shared_ptr<mol::haptics::ProxyContact> contact_solver_;
  std::uint64_t surface_key_ = ~0ull;
  std::shared_ptr<const mol::TrackingTarget> target_;
  std::uint64_t target_press_ = 0, answered_press_ = 0;
  std::future<mol::AtomPath> path_job_;
  std::uint64_t path_press_ = 0;
  double path_grab_frame_ = 0.0;
  glm::dvec3 path_grab_point_{0.0};
  std::vector<std::uint32_t> touch_index_;  // surface atom -> document atom, of contact_solver_
  std::future<BuiltContact> contact_job_;   // the next surface, built off the UI thread
  std::uint64_t contact_job_key_ = ~0ull;

  // Not running: the stylus's contact, found synchronously.
  glm::dvec3 headless_proxy_{0.0}, headless_normal_{0.0, 0.0, 1.0};
  bool headless_contact_ = false;
  std::uint64_t headless_key_ = ~0ull;

  void note(std::string line) { log_.push_back("haptics: " + std::move(line)); }
  std::vector<std::string> log_;
  std::uint64_t logged_faults_ = 0;
  bool logged_grab_ = false;
  HapticsStatus status_;
  HapticsPlot plot_;
  std::uint64_t revision_ = 0;
};

}  // namespace tessera::app
