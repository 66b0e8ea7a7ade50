// A molecule document streaming a trajectory: the drawn positions are the chosen frame's, the
// frame and trajectory survive a session round trip, and playback advances on the timeline.
#include <gtest/gtest.h>
#include <imgui.h>

#include "tessera/app/molecule_document.hpp"
#include "tessera/app/panels.hpp"
#include "tessera/io/session_file.hpp"
#include "tessera/io/traj/open_trajectory.hpp"
#include "null_imgui.hpp"
#include "test_paths.hpp"

using namespace tessera;
using namespace tessera::app;

TEST(TrajectoryDocument, ShowsTheRequestedFrameAndRoundTripsThroughTheSession) {
  Workbench wb;
  auto& doc = dynamic_cast<MoleculeDocument&>(wb.open(test::shared_data("mol/traj/md.gro")));
  doc.attach_trajectory(test::shared_data("mol/traj/md.xtc"));
  EXPECT_EQ(doc.player()->frame_count(), 51u);
  doc.player()->set_frame(37);
  auto reader = io::open_trajectory(test::shared_data("mol/traj/md.xtc"));
  mol::Frame f;
  reader->read_frame(37, f);
  ASSERT_EQ(doc.positions().size(), f.positions.size());
  for (std::size_t i = 0; i < f.positions.size(); i += 97) EXPECT_EQ(doc.positions()[i], f.positions[i]);
  EXPECT_NE(doc.positions()[0], doc.molecule().positions[0]);  // not frame 0 any more

  auto path = test::out_dir("trajdoc") / "s.json";
  wb.save_session(path);
  auto j = io::read_session_file(path);
  EXPECT_EQ(j["mol"]["documents"][0]["frame"], 37);
  EXPECT_FALSE(std::filesystem::path(j["mol"]["documents"][0]["trajectory"].get<std::string>()).is_absolute());
  Workbench again;
  again.load_session(path);
  auto& d2 = dynamic_cast<MoleculeDocument&>(*again.workspace(WorkspaceKind::mol).documents.at(0));
  EXPECT_EQ(d2.player()->frame(), 37u);
  EXPECT_EQ(d2.positions()[5], f.positions[5]);
}

TEST(TrajectoryDocument, TimelineAdvancesWhilePlayingAndLoops) {
  test::NullImGui imgui;
  Workbench wb;
  GuiState gui;
  auto& doc = dynamic_cast<MoleculeDocument&>(wb.open(test::shared_data("mol/traj/md.gro")));
  doc.attach_trajectory(test::shared_data("mol/traj/md.xtc"));
  doc.player()->clock().playing = true;
  doc.player()->clock().fps = 10;
  imgui.frame([&] { draw_timeline_panel(wb, gui, 0.35); });  // 3.5 frames at 10 fps
  EXPECT_EQ(doc.player()->frame(), 3u);
  doc.player()->set_frame(50);
  imgui.frame([&] { draw_timeline_panel(wb, gui, 0.1); });
  EXPECT_EQ(doc.player()->frame(), 0u);  // looped
}

TEST(TrajectoryDocument, MismatchedAtomCountIsRefused) {
  Workbench wb;
  auto& doc = dynamic_cast<MoleculeDocument&>(wb.open(test::shared_data("mol/pdb/1crn.pdb")));
  EXPECT_THROW(doc.attach_trajectory(test::shared_data("mol/traj/md.xtc")), Error);
}
