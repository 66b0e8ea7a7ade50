// The haptics layer while a device runs: starting and stopping the servo loop, the per-frame
// hand-over (docs/haptics.md "Servo loop"), and the answer to a press (the grab).
#include <algorithm>
#include <chrono>
#include <cstdio>

#include "tessera/app/layers/haptics_layer.hpp"
#include "tessera/app/molecule_document.hpp"
#include "tessera/haptics/hid_open.hpp"

namespace tessera::app {

void HapticsLayer::start(std::unique_ptr<haptics::Device> device) {
  stop();
  const Bounds b = doc_.bounds();
  if (!device) {
    if (rep_.device.empty() || rep_.device == "virtual") {
      // The workspace map needs the device's caps; the virtual device's come from its params.
      const haptics::DeviceCaps caps = haptics::VirtualDevice(hand_).info().caps;
      map_ = haptics::fit_workspace(b, caps);
      const glm::dvec3 start = stylus_set_ ? stylus_ : (b.empty() ? glm::dvec3(0.0) : b.center() + glm::dvec3(0, 0, 0.6 * b.size().z));
      device = std::make_unique<haptics::VirtualDevice>(hand_, map_.to_device(start));
    } else {
      const auto devices = haptics::enumerate_hid_devices();
      auto it = std::find_if(devices.begin(), devices.end(), [&](const haptics::HidDeviceInfo& d) { return d.path == rep_.device; });
      if (it == devices.end()) throw Error(StatusCode::io_error, "haptics: device " + rep_.device + " is not connected");
      device = haptics::open_hid_device(*it);
    }
  }
  map_ = haptics::fit_workspace(b, device->info().caps);
  virtual_ = dynamic_cast<haptics::VirtualDevice*>(device.get());
  status_ = {};
  status_.device = device->info().name;
  plot_ = {};
  controller_ = std::make_unique<haptics::HapticController>(std::move(device));
  target_.reset();
  target_press_ = answered_press_ = 0;
  contact_solver_.reset();
  surface_key_ = ~0ull;
  publish(haptics::steady_seconds());
  haptics::HapticController* c = controller_.get();
  loop_.start([c](double now, double dt) { c->tick(now, dt); });
  status_.running = true;
  logged_faults_ = 0;
  note("started on " + status_.device + (virtual_ ? " (the mouse over the view moves it; G is its button)" : ""));
  touch();
}

void HapticsLayer::stop() {
  const bool was = controller_ != nullptr;
  loop_.stop();  // the last tick has returned: the controller (and its device) can go
  if (contact_job_.valid()) contact_job_.wait();
  contact_job_ = {};
  if (was) {
    const haptics::ServoStats st = loop_.stats();
    char b[160];
    std::snprintf(b, sizeof b, "stopped after %llu ticks: %.0f Hz, jitter p99 %.0f µs%s", static_cast<unsigned long long>(st.ticks),
                  st.rate_hz, st.jitter_p99_us, st.realtime ? " (real-time)" : "");
    note(b);
  }
  if (path_job_.valid()) path_job_.wait();
  path_job_ = {};
  controller_.reset();
  virtual_ = nullptr;
  contact_solver_.reset();
  target_.reset();
  status_.running = false;
  status_.grabbed = status_.in_contact = false;
  touch();
}

void HapticsLayer::publish(double now_s) {
  haptics::HapticInput& in = controller_->input().write_slot();
  in.coupling = coupling_;
  in.map = map_;
  in.clock = {};
  if (const TrajectoryPlayer* p = doc_.player()) {
    in.clock.frame = p->fractional_frame();
    in.clock.wall_s = now_s;
    in.clock.fps = p->clock().playing ? p->clock().fps : 0.0;
    in.clock.last_frame = double(p->frame_count() ? p->frame_count() - 1 : 0);
  }
  in.target = target_;
  in.target_press = target_press_;
  in.contact = coupling_.mode == haptics::HapticMode::feel ? contact_solver_ : nullptr;
  controller_->input().publish();
}

void HapticsLayer::answer_press(const haptics::HapticOutput& out) {
  answered_press_ = out.press;
  std::uint32_t atom = mol::haptics::no_atom;
  if (coupling_.mode == haptics::HapticMode::feel && out.press_atom < touch_index_.size()) {
    atom = touch_index_[out.press_atom];
  } else {
    // Track: the selected atom nearest the stylus, within reach of a hand's aim.
    constexpr double kReach = 3.0;  // Å
    double best = kReach;
    const auto pos = doc_.positions();
    for (std::uint32_t i : doc_.require_selection(rep_.selection.empty() ? "all" : rep_.selection)) {
      const double d = glm::length(glm::dvec3(pos[i]) - out.press_point_a);
      if (d < best) best = d, atom = i;
    }
  }
  if (atom == mol::haptics::no_atom) {
    status_.message = "nothing to grab within 3 Å: the stylus is held where it was pressed";
    note(status_.message);
    return;
  }
  const auto& m = doc_.molecule();
  const auto& res = m.residues[m.residue[atom]];
  char what[160];
  std::snprintf(what, sizeof what, "grabbed %s %d %s", res.name.c_str(), res.resid, m.name[atom].c_str());
  status_.message = what;
  status_.grabbed_atom = atom;
  note(what);
  const TrajectoryPlayer* p = doc_.player();
  if (!p) {
    // A static structure: the thesis' lock in place.
    const std::vector<glm::dvec3> still{glm::dvec3(doc_.positions()[atom])};
    target_ = std::make_shared<mol::TrackingTarget>(still, 0.0, out.press_point_a, tracking_);
    target_press_ = out.press;
    return;
  }
  path_press_ = out.press;
  path_grab_frame_ = p->fractional_frame();
  path_grab_point_ = out.press_point_a;
  status_.path_loading = true;
  // The path is read off the UI thread, on a reader of its own; the device holds still meanwhile.
  path_job_ = std::async(std::launch::async, [reader = std::shared_ptr<mol::TrajectoryReader>(p->open_reader()), atom,
                                                transform = p->frame_transform()] {
    return mol::extract_atom_path(*reader, atom, transform);  // through the view's alignment
  });
}

void HapticsLayer::wait_for_grab() {
  if (path_job_.valid()) path_job_.wait();
}

void HapticsLayer::frame(double now_s) {
  if (!controller_) {
    headless_contact();
    return;
  }
  if (coupling_.mode == haptics::HapticMode::feel) {
    // A new frame or new settings: the next surface is built on a thread of its own (the servo
    // keeps touching the last one meanwhile) and handed over when it is ready.
    if (contact_job_.valid() && contact_job_.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
      BuiltContact built = contact_job_.get();
      contact_solver_ = std::move(built.solver);
      touch_index_ = std::move(built.index);
      surface_key_ = contact_job_key_;
    }
    const std::uint64_t key = surface_key();
    if (key != surface_key_ && !contact_job_.valid()) {
      contact_job_key_ = key;
      contact_job_ = std::async(std::launch::async, [inputs = contact_inputs()]() mutable {
        BuiltContact b{build_contact(inputs), std::move(inputs.index)};
        return b;
      });
    }
  }
  if (path_job_.valid() && path_job_.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
    mol::AtomPath path = path_job_.get();
    status_.path_loading = false;
    if (!path.status.ok()) status_.message += ": " + path.status.message;
    if (!path.positions.empty()) {
      target_ = std::make_shared<mol::TrackingTarget>(path.positions, path_grab_frame_, path_grab_point_, tracking_);
      target_press_ = path_press_;
    }
  }
  publish(now_s);
  controller_->output().update();
  const haptics::HapticOutput& out = controller_->output().read();
  if (out.press > answered_press_ && out.pressed) answer_press(out);
  if (!out.pressed) status_.grabbed_atom = out.grabbed ? status_.grabbed_atom : mol::haptics::no_atom;
  status_.servo = loop_.stats();
  status_.stylus = out.cursor_a;
  status_.proxy = out.proxy_a;
  status_.normal = out.normal;
  status_.target = out.target_a;
  status_.in_contact = out.in_contact;
  status_.grabbed = out.grabbed;
  status_.pressed = out.pressed;
  status_.contact_atom = out.contact_atom < touch_index_.size() ? touch_index_[out.contact_atom] : mol::haptics::no_atom;
  status_.force_n = glm::length(out.force_n);
  status_.tracking_error_a = out.tracking_error_a;
  status_.faults = out.faults;
  status_.fault = out.fault;
  if (out.faults > logged_faults_) {
    logged_faults_ = out.faults;
    note(std::string("fault: ") + out.fault);
  }
  if (logged_grab_ && !out.pressed) note("released");
  logged_grab_ = out.pressed;
  // The plot keeps one point per 10 ms of the last seconds.
  controller_->samples().drain([&](const haptics::HapticSample& s) {
    if (!plot_.t_s.empty() && s.t_s - plot_.t_s.back() < 0.01f) return;
    plot_.t_s.push_back(s.t_s);
    plot_.force_n.push_back(s.force_n);
    plot_.error_a.push_back(s.error_a);
  });
  if (plot_.t_s.size() > HapticsPlot::capacity) {
    const std::size_t cut = plot_.t_s.size() - HapticsPlot::capacity;
    for (auto* v : {&plot_.t_s, &plot_.force_n, &plot_.error_a}) v->erase(v->begin(), v->begin() + std::ptrdiff_t(cut));
  }
  ++revision_;  // the stylus moves every frame
}

}  // namespace tessera::app
