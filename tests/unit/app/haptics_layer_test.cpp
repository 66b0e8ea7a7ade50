// The haptics layer: settings survive a session, the stylus's contact on crambin's SES without a
// device (what golden images and sessions show), and the running servo on the virtual device:
// a press grabs the nearest atom, a release lets go, stopping joins the thread.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "tessera/app/layers/haptics_layer.hpp"
#include "tessera/app/layers/registry.hpp"
#include "tessera/app/molecule_document.hpp"
#include "tessera/app/workbench.hpp"
#include "tessera/mol/haptics/ses_surface.hpp"
#include "test_paths.hpp"

using namespace tessera;
using namespace tessera::app;
using nlohmann::json;

namespace {

HapticsLayer& add_haptics(MoleculeDocument& d) {
  return dynamic_cast<HapticsLayer&>(d.layers().add(make_molecule_layer("haptics", d)));
}

// The atom of crambin farthest along +x and a point `inside` Å below its outermost point.
glm::dvec3 pressed_point(const MoleculeDocument& d, double inside, std::uint32_t* atom = nullptr) {
  const auto& m = d.molecule();
  std::uint32_t best = 0;
  for (std::uint32_t i = 0; i < m.atom_count(); ++i)
    if (m.positions[i].x + m.radius[i] > m.positions[best].x + m.radius[best]) best = i;
  if (atom) *atom = best;
  return glm::dvec3(m.positions[best]) + glm::dvec3(m.radius[best] - inside, 0.0, 0.0);
}

// The window's frames for `seconds`: the layer hands the servo its input and takes its output.
void run_frames(HapticsLayer& h, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    h.frame(haptics::steady_seconds());
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

}  // namespace

TEST(HapticsLayer, SettingsRoundTripThroughTheSession) {
  Workbench wb;
  auto& d = dynamic_cast<MoleculeDocument&>(wb.open(test::shared_data("mol/pdb/1crn.pdb")));
  auto& h = add_haptics(d);
  json s = h.settings();
  s["surface"] = "vdw";
  s["coupling"]["mode"] = "feel";
  s["coupling"]["stiffness"] = 0.3;
  s["tracking"]["motion_scale"] = 2.5;
  s["contact"]["mu_s_oxygen"] = 0.9;
  s["charge"]["cursor_charge"] = -1.0;
  s["stylus"] = {1.0, 2.0, 3.0};
  h.apply_settings(s);
  EXPECT_EQ(h.representation().surface, HapticSurface::vdw);
  EXPECT_EQ(h.coupling().mode, haptics::HapticMode::feel);
  EXPECT_DOUBLE_EQ(h.tracking().motion_scale, 2.5);
  EXPECT_DOUBLE_EQ(h.contact().mu_s_oxygen, 0.9);
  EXPECT_EQ(h.stylus(), glm::dvec3(1.0, 2.0, 3.0));
  auto& again = add_haptics(d);
  again.apply_settings(h.settings());
  EXPECT_EQ(again.settings(), h.settings());
  // Bad input names the key.
  json bad = s;
  bad["stylus"] = {1.0, "x"};
  try {
    again.apply_settings(bad);
    FAIL() << "a bad stylus was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("stylus"), std::string::npos) << e.what();
  }
  bad = s;
  bad["coupling"]["stiffness"] = 99.0;
  EXPECT_THROW(again.apply_settings(bad), Error);
  EXPECT_DOUBLE_EQ(again.coupling().stiffness_n_per_mm, 0.3) << "a refused entry changes nothing";
}

TEST(HapticsLayer, StylusPressedIntoCrambinTouchesTheSesAtItsContactPoint) {
  Workbench wb;
  auto& d = dynamic_cast<MoleculeDocument&>(wb.open(test::shared_data("mol/pdb/1crn.pdb")));
  auto& h = add_haptics(d);
  json s = h.settings();
  s["coupling"]["mode"] = "feel";
  s["selection"] = "all";
  std::uint32_t atom = 0;
  const glm::dvec3 p = pressed_point(d, 0.8, &atom);
  s["stylus"] = {p.x, p.y, p.z};
  h.apply_settings(s);
  const LayerBatches& b = h.batches();
  ASSERT_EQ(b.spheres.size(), 1u);
  ASSERT_EQ(b.spheres[0].center_radius.size(), 2u) << "stylus and contact point";
  const HapticsStatus& st = h.status();
  ASSERT_TRUE(st.in_contact);
  EXPECT_EQ(st.contact_atom, atom);
  // The stylus sphere rests on the SES: its centre (the proxy) is one stylus radius out
  // (independently: the exact surface's signed distance), the contact point on it, and neither is
  // inside a van der Waals sphere; it is where the stylus went in, within the pushed depth.
  std::vector<glm::dvec4> atoms;
  for (std::size_t i = 0; i < d.molecule().atom_count(); ++i)
    atoms.push_back(glm::dvec4(glm::dvec3(d.molecule().positions[i]), d.molecule().radius[i]));
  const mol::haptics::SesSurface ses(atoms, 1.4, mol::haptics::SesCandidates::brute_force);
  mol::haptics::SurfacePoint sp;
  const double r = h.representation().stylus_radius;
  ASSERT_TRUE(ses.closest(st.proxy, 3.0, sp));
  EXPECT_NEAR(sp.distance, r, 1e-4);
  const glm::dvec3 touch = st.proxy - st.normal * r;
  ASSERT_TRUE(ses.closest(touch, 3.0, sp));
  EXPECT_NEAR(sp.distance, 0.0, 1e-4);
  for (const auto& a : atoms) EXPECT_GE(glm::length(touch - glm::dvec3(a)) - a.w, -1e-4);
  EXPECT_LT(glm::length(touch - p), 1.0);  // friction and the SES's bulges keep it near
  EXPECT_GT(touch.x, p.x + 0.5);  // held out on the surface, not at the stylus
  EXPECT_EQ(b.spheres[0].center_radius[1], glm::vec4(glm::vec3(touch - d.origin()), float(0.75 * r)));
  // Track mode shows the stylus alone.
  s["coupling"]["mode"] = "track";
  h.apply_settings(s);
  EXPECT_EQ(h.batches().spheres.at(0).center_radius.size(), 1u);
}

TEST(HapticsLayer, VirtualDeviceGrabsTheNearestAtomAndLetsGo) {
  Workbench wb;
  auto& d = dynamic_cast<MoleculeDocument&>(wb.open(test::shared_data("mol/pdb/1crn.pdb")));
  auto& h = add_haptics(d);
  json s = h.settings();
  s["selection"] = "all";
  std::uint32_t atom = 0;
  const glm::dvec3 p = pressed_point(d, 1.0, &atom);
  s["stylus"] = {p.x, p.y, p.z};
  h.apply_settings(s);
  h.start();
  ASSERT_TRUE(h.running());
  ASSERT_NE(h.virtual_device(), nullptr);
  auto run_for = [&](double seconds) { run_frames(h, seconds); };
  run_for(0.15);
  EXPECT_NEAR(glm::length(h.status().stylus - p), 0.0, 0.05) << "the stylus starts where the session put it";
  h.set_button(true);
  run_for(0.15);
  EXPECT_TRUE(h.status().grabbed);
  EXPECT_EQ(h.status().grabbed_atom, atom);
  EXPECT_NE(h.status().message.find("grabbed"), std::string::npos) << h.status().message;
  // Pull the hand 10 Å away: the device is held at the atom, with a force toward it.
  h.set_stylus(p + glm::dvec3(10.0, 0.0, 0.0));
  run_for(0.3);
  EXPECT_GT(h.status().force_n, 0.1);
  EXPECT_LE(h.status().force_n, h.coupling().max_force_n + 1e-9);
  h.set_button(false);
  run_for(0.05);
  EXPECT_FALSE(h.status().grabbed);
  EXPECT_EQ(h.status().force_n, 0.0);
  EXPECT_GT(h.status().servo.ticks, 300u);
  EXPECT_FALSE(h.plot().t_s.empty());
  h.stop();
  EXPECT_FALSE(h.running());
}

// The felt path is the drawn one: with the player's alignment on, the grabbed atom's path goes
// through the same per-frame fit as the view (the player's own frames are the reference).
TEST(HapticsLayer, GrabbedPathFollowsTheViewsAlignment) {
  Workbench wb;
  auto& d = dynamic_cast<MoleculeDocument&>(wb.open(test::shared_data("mol/traj/tem1/tem1_water.pqr")));
  d.attach_trajectory(test::shared_data("mol/traj/tem1/tem1_water_40ps.xtc"));
  TrajectoryPlayer& p = *d.player();
  p.set_alignment("backbone");
  const std::size_t og = 716;  // Ser70 OG
  auto reader = p.open_reader();
  const mol::AtomPath aligned = mol::extract_atom_path(*reader, og, p.frame_transform());
  ASSERT_TRUE(aligned.status.ok()) << aligned.status.message;
  auto raw_reader = p.open_reader();
  const mol::AtomPath raw = mol::extract_atom_path(*raw_reader, og);
  double moved = 0.0;
  for (std::size_t f : {0u, 60u, 199u}) {
    p.set_frame(f);
    const glm::dvec3 shown(p.positions()[og]);
    EXPECT_NEAR(glm::length(aligned.positions[f] - shown), 0.0, 1e-3) << "frame " << f;
    moved = std::max(moved, glm::length(raw.positions[f] - shown));
  }
  EXPECT_GT(moved, 0.1) << "the alignment must matter for this check to mean anything";
}

// feel mode while running: the surface is built off the UI thread and handed to the servo; the
// virtual hand pushed into crambin meets it and is pushed back.
TEST(HapticsLayer, RunningFeelModeTouchesTheSurface) {
  Workbench wb;
  auto& d = dynamic_cast<MoleculeDocument&>(wb.open(test::shared_data("mol/pdb/1crn.pdb")));
  auto& h = add_haptics(d);
  json s = h.settings();
  s["selection"] = "all";
  s["coupling"]["mode"] = "feel";
  std::uint32_t atom = 0;
  const glm::dvec3 outside = pressed_point(d, -3.0, &atom);  // 3 Å out along +x
  s["stylus"] = {outside.x, outside.y, outside.z};
  h.apply_settings(s);
  h.start();
  auto run_for = [&](double seconds) { run_frames(h, seconds); };
  run_for(0.2);
  EXPECT_FALSE(h.status().in_contact);
  h.set_stylus(pressed_point(d, 1.0));  // the hand 1 Å inside the surface
  run_for(1.0);
  EXPECT_TRUE(h.status().in_contact);
  EXPECT_EQ(h.status().contact_atom, atom);
  EXPECT_GT(h.status().force_n, 0.05);
  EXPECT_GT(h.status().proxy.x, h.status().stylus.x) << "the proxy is held outside, toward +x";
  h.stop();
}
