// tessera haptics track TOP TRAJ --atom SEL: the thesis' time-based haptic feedback (§3.5.2) run
// for real: the servo thread at 1 kHz drives the virtual device along the grabbed atom's
// magnified path while the trajectory plays, and reports what a user's hand would meet: rate,
// period jitter, force, tracking error, energy the passivity controller had to take out. With
// --render-load the workbench renders FILE headless the whole time, as the window would.
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "mol_frames.hpp"
#include "param_options.hpp"
#include "tessera/app/headless.hpp"
#include "tessera/app/workbench.hpp"
#include "tessera/core/bounds.hpp"
#include "tessera/core/camera.hpp"
#include "tessera/haptics/haptic_controller.hpp"
#include "tessera/haptics/servo_loop.hpp"
#include "tessera/haptics/virtual_device.hpp"
#include "tessera/io/traj/open_trajectory.hpp"
#include "tessera/mol/haptics/atom_path.hpp"
#include "tessera/mol/selection/selection.hpp"

namespace tessera::cli {
namespace {

struct TrackArgs {
  std::string top, traj, atom, device = "virtual", render_load;
  double seconds = 5.0, fps = 10.0;
  bool json = false, skip_bad_frames = false, no_realtime = false;
  mol::TrackingParams tracking;
  haptics::CouplingParams coupling;
  haptics::VirtualHandParams hand;
  haptics::ServoParams servo;
};

void run_track(const TrackArgs& a, CommandContext& ctx) {
  if (a.device != "virtual")
    throw Error(StatusCode::invalid_input, "--device " + a.device +
                                               ": only the virtual device can be scripted; hardware devices are driven from the window");
  io::StructureReadParams rp;
  rp.compute_secondary = false;
  const mol::Molecule mol = read_topology(a.top, rp, false);
  std::vector<std::uint32_t> picked;
  try {
    picked = mol::select(mol, a.atom);
  } catch (const ParseError& e) {
    throw Error(StatusCode::invalid_input, "--atom \"" + a.atom + "\": " + e.what());
  }
  if (picked.empty()) throw Error(StatusCode::invalid_input, "--atom \"" + a.atom + "\" selects no atom of " + a.top);
  if (picked.size() > 1)
    std::fprintf(stderr, "tessera: warning: --atom selects %zu atoms; tracking the first (index %u)\n", picked.size(), picked[0]);
  const std::uint32_t atom = picked[0];

  auto reader = io::open_trajectory(a.traj, mol.atom_count());
  if (reader->damage().damaged && !a.skip_bad_frames) throw Error(StatusCode::parse_error, reader->damage().message + kSkipHint);
  const mol::AtomPath path = mol::extract_atom_path(*reader, atom);
  if (path.positions.empty()) throw Error(path.status.code, path.status.message);
  if (!path.status.ok()) {
    if (!a.skip_bad_frames) throw Error(path.status.code, path.status.message + kSkipHint);
    std::fprintf(stderr, "tessera: warning: %s\n", path.status.message.c_str());
  }

  Bounds bounds;
  for (const auto& p : mol.positions) bounds.add(glm::dvec3(p));
  haptics::HapticInput in;
  in.coupling = a.coupling;
  in.map = haptics::fit_workspace(bounds, haptics::VirtualDevice(a.hand).info().caps);
  // The stylus starts at rest on the atom, as a user's hand would hold it there before pressing.
  const glm::dvec3 start_mm = in.map.to_device(path.positions.front());
  auto device = std::make_unique<haptics::VirtualDevice>(a.hand, start_mm);
  haptics::VirtualDevice* hand = device.get();
  haptics::HapticController controller(std::move(device));
  controller.input().publish(in);

  haptics::ServoLoop loop;
  haptics::ServoParams servo = a.servo;
  if (a.no_realtime) servo.realtime = false;
  loop.start([&](double now, double dt) { controller.tick(now, dt); }, servo);
  // The script: press, then answer the press with the grab, as the workspace does.
  hand->set_buttons(1);
  std::uint64_t press = 0;
  for (int i = 0; i < 1000 && press == 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    controller.output().update();
    press = controller.output().read().press;
  }
  if (press == 0) throw Error(StatusCode::internal, "the servo thread did not see the button press");
  in.target = std::make_shared<mol::TrackingTarget>(path.positions, 0.0, controller.output().read().press_point_a, a.tracking);
  in.target_press = press;
  in.clock = {.frame = 0.0, .wall_s = haptics::steady_seconds(), .fps = a.fps, .last_frame = double(path.positions.size() - 1)};
  controller.input().publish(in);
  const double t_end = haptics::steady_seconds() + a.seconds;

  app::BenchResult render{};
  int render_rounds = 0;
  if (!a.render_load.empty()) {
    app::Workbench wb;
    if (a.render_load.ends_with(".json")) {
      wb.load_session(a.render_load);
    } else {
      wb.open(a.render_load);
      wb.camera().set_view(StandardView::front);
      wb.fit_view();
    }
    double ms = 0.0;
    while (haptics::steady_seconds() < t_end) {
      const app::BenchResult r = app::bench_render(wb, 1920, 1080, 5, std::nullopt, true);
      ms += r.ms_per_frame;
      ++render_rounds;
      render = r;
    }
    render.ms_per_frame = render_rounds ? ms / render_rounds : 0.0;
  } else {
    while (haptics::steady_seconds() < t_end) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  loop.stop();
  const haptics::ServoStats st = loop.stats();
  controller.output().update();
  const haptics::HapticOutput& out = controller.output().read();

  const std::size_t res = mol.residue[atom];
  nlohmann::json j = {
      {"atom", {{"index", atom}, {"name", mol.name[atom]}, {"resname", mol.residues[res].name}, {"resid", mol.residues[res].resid}}},
      {"frames", path.positions.size()},
      {"fps", a.fps},
      {"seconds", st.seconds},
      {"ticks", st.ticks},
      {"rate_hz", st.rate_hz},
      {"jitter_p99_us", st.jitter_p99_us},
      {"jitter_max_us", st.jitter_max_us},
      {"overruns", st.overruns},
      {"realtime", st.realtime},
      {"spin_us", st.spin_us},
      {"max_force", controller.max_force_n()},
      {"max_tracking_error", controller.max_tracking_error_a()},
      {"energy_drift", std::max(0.0, -controller.passivity().min_deficit_j())},
      {"interpolation", mol::to_string(a.tracking.interpolation)},
      {"motion_scale", a.tracking.motion_scale},
      {"mm_per_angstrom", in.map.mm_per_a},
      {"faults", out.faults},
  };
  if (out.faults) j["fault"] = std::string(out.fault);
  if (render_rounds) j["render"] = {{"target", a.render_load}, {"ms_per_frame", render.ms_per_frame}, {"device", render.device}};
  if (a.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("%s %s %d: %.0f Hz, jitter p99 %.0f µs (max %.0f), max force %.2f N, max tracking error %.3f Å, energy drift %.3g J\n",
                mol.residues[res].name.c_str(), mol.name[atom].c_str(), mol.residues[res].resid, st.rate_hz, st.jitter_p99_us,
                st.jitter_max_us, controller.max_force_n(), controller.max_tracking_error_a(),
                std::max(0.0, -controller.passivity().min_deficit_j()));
  }
  ctx.exit_code = out.faults ? 1 : 0;
}

}  // namespace

void register_haptics_track(CLI::App& haptics, CommandContext& ctx) {
  auto a = std::make_shared<TrackArgs>();
  auto* cmd = haptics.add_subcommand("track", "Grab an atom with the virtual device and follow it while the trajectory plays (thesis §3.5.2)");
  cmd->add_option("topology", a->top, "Structure with the atoms (.pdb .gro .pqr ...)")->required();
  cmd->add_option("trajectory", a->traj, "Trajectory (.xtc .trr .dcd ...)")->required();
  cmd->add_option("--atom", a->atom, "Selection of the atom to grab (docs/selection.md); the first atom is taken")->required();
  cmd->add_option("--device", a->device, "virtual (hardware devices are driven from the window)")->capture_default_str();
  cmd->add_option("--seconds", a->seconds, "Wall-clock seconds to run the servo loop")->capture_default_str()->check(CLI::Range(0.05, 3600.0));
  cmd->add_option("--fps", a->fps, "Playback: trajectory frames per second")->capture_default_str()->check(CLI::Range(0.0, 1000.0));
  cmd->add_option("--render-load", a->render_load, "Render this session or file headless (1920x1080) the whole time, as the window would");
  cmd->add_flag("--no-realtime", a->no_realtime, "Do not ask for SCHED_FIFO for the servo thread");
  cmd->add_flag("--json", a->json, "One JSON object on stdout");
  cmd->add_flag("--skip-bad-frames", a->skip_bad_frames, "Follow the path up to the last good frame of a damaged trajectory (a warning says so)");
  add_field_options(*cmd, mol::haptic_tracking_fields, a->tracking);
  add_field_options(*cmd, haptics::haptic_coupling_fields, a->coupling);
  add_field_options(*cmd, haptics::virtual_hand_fields, a->hand);
  add_field_options(*cmd, haptics::servo_fields, a->servo);
  cmd->callback([a, &ctx] { run_guarded(a->top, [&] { run_track(*a, ctx); }); });
}

}  // namespace tessera::cli
