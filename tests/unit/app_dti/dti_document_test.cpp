// DTI documents in the workbench on the shared small_64D tensors: they open into the molecular
// workspace, the FA slice draws one quad per voxel in its FA grey, the fibres layer draws one
// segment per track step in the documented colours, the session keeps tracking settings and
// tracks again on load, and bad settings are refused without touching the document.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "tessera/app/dti_document.hpp"
#include "tessera/app/dti_loading.hpp"
#include "tessera/app/layers/fa_slice_layer.hpp"
#include "tessera/app/layers/fibres_layer.hpp"
#include "tessera/app/workbench.hpp"
#include "tessera/core/status.hpp"
#include "tessera/dti/tubelets.hpp"
#include "tessera/io/dti/trk.hpp"
#include "test_paths.hpp"

using namespace tessera;
using namespace tessera::app;
using nlohmann::json;

namespace {

const char* kNrrd = "dti/small_64D_tensor/small_64D_dti.nhdr";

DtiDocument& open_small64d(Workbench& wb) { return dynamic_cast<DtiDocument&>(wb.open(test::shared_data(kNrrd))); }

std::size_t step_count(const dti::Tracks& t) { return t.points.size() - t.track_count(); }

}  // namespace

TEST(DtiDocument, OpensIntoTheMolecularWorkspaceWithSliceAndFibres) {
  Workbench wb;
  DtiDocument& d = open_small64d(wb);
  EXPECT_EQ(std::string(d.kind()), "dti");
  EXPECT_EQ(wb.active_kind(), WorkspaceKind::mol);
  ASSERT_EQ(d.layers().size(), 2u);
  EXPECT_EQ(d.layers()[0].type(), "fa_slice");
  EXPECT_EQ(d.layers()[1].type(), "fibres");
  // 10 voxels of 2 mm: the box spans 20 mm along each index axis.
  const Bounds b = d.bounds();
  EXPECT_GT(b.size().x, 19.0);
  EXPECT_EQ(d.tracks(), nullptr);
  EXPECT_NE(d.summary().find("10x10x10"), std::string::npos) << d.summary();
}

TEST(DtiDocument, FaSliceIsOneQuadPerVoxelInItsFaGrey) {
  Workbench wb;
  DtiDocument& d = open_small64d(wb);
  auto& slice = dynamic_cast<FaSliceLayer&>(d.layers()[0]);
  slice.edit().axis = 2;
  slice.edit().index = 4;
  const LayerBatches& b = slice.batches();
  ASSERT_EQ(b.meshes.size(), 1u);
  const MeshData& m = b.meshes[0];
  ASSERT_EQ(m.triangles.size(), 100u * 6);
  ASSERT_EQ(m.triangle_colors.size(), 200u);
  // Voxel (i, j) of slice k = 4 is quad i + 10 j; its grey is round(255 FA) (black when masked out).
  const auto& v = d.volume();
  int checked = 0;
  for (int j = 0; j < 10; ++j)
    for (int i = 0; i < 10; ++i) {
      const std::size_t vox = v.grid.index(i, j, 4);
      const int grey = v.mask[vox] ? int(std::lround(std::clamp(double(d.fa().values[vox]), 0.0, 1.0) * 255)) : 0;
      const Rgba c = m.triangle_colors[2 * std::size_t(i + 10 * j)];
      EXPECT_EQ(int(c & 0xff), grey) << i << "," << j;
      checked += grey > 0;
    }
  EXPECT_GT(checked, 50);
}

TEST(DtiDocument, TrackingDrawsOneTubeletOrSegmentPerStepColouredByDirectionOrWestin) {
  Workbench wb;
  DtiDocument& d = open_small64d(wb);
  d.tracking.min_length_mm = 4;
  d.set_tracks(d.run_tracking(Progress::none()));
  ASSERT_NE(d.tracks(), nullptr);
  const dti::Tracks& t = *d.tracks();
  ASSERT_GT(t.track_count(), 100u);
  const auto& tensors = d.point_tensors();
  ASSERT_EQ(tensors.size(), t.points.size());
  for (const auto& x : tensors) ASSERT_TRUE(x.finite());
  auto& fibres = dynamic_cast<FibresLayer&>(d.layers()[1]);
  // Tubelets by default: one per step (tracks have no repeated points here), two colours each.
  const LayerBatches& b = fibres.batches();
  ASSERT_EQ(b.tubelets.size(), 1u);
  EXPECT_EQ(b.tubelets[0].count(), step_count(t));
  EXPECT_EQ(fibres.tubelet_count(), step_count(t));
  EXPECT_EQ(b.tubelets[0].colors.size(), 2 * step_count(t));
  EXPECT_EQ(b.tubelets[0].colors[0], dti::tensor_color(tensors[0], dti::TubeletColoring::direction));
  for (const glm::vec4& r : b.tubelets[0].radii) {
    EXPECT_GT(r.x, 0.0f);
    EXPECT_LE(r.x, 0.5f + 1e-5f);  // radius_scale: the largest eigenvalue's semi-axis
    EXPECT_LE(r.y, r.x + 1e-6f);   // r1 belongs to l2 >= l3
  }
  // Streamlines: one segment per step, the mean of its two points' colours.
  fibres.edit().mode = FibreMode::streamlines;
  const LayerBatches& l = fibres.batches();
  EXPECT_TRUE(l.tubelets.empty());
  ASSERT_EQ(l.lines.size(), 1u);
  EXPECT_EQ(l.lines[0].segment_count(), step_count(t));
  const Rgba c0 = dti::tensor_color(tensors[0], dti::TubeletColoring::direction), c1 = dti::tensor_color(tensors[1], dti::TubeletColoring::direction);
  EXPECT_EQ(red(l.lines[0].colors[0]), (red(c0) + red(c1)) / 2);
  fibres.edit().coloring = FibreColoring::westin;
  const Rgba w0 = dti::tensor_color(tensors[0], dti::TubeletColoring::westin), w1 = dti::tensor_color(tensors[1], dti::TubeletColoring::westin);
  EXPECT_EQ(green(fibres.batches().lines[0].colors[0]), (green(w0) + green(w1)) / 2);
  EXPECT_EQ(blue(fibres.batches().lines[0].colors[0]), 0);  // Westin blends green, yellow and red only
}

TEST(DtiDocument, SessionKeepsTrackingAndTracksAgainOnLoad) {
  const auto dir = test::out_dir("dti_document");
  {
    Workbench wb;
    DtiDocument& d = open_small64d(wb);
    d.tracking.fa_threshold = 0.25;
    d.tracking.max_angle_deg = 30;
    d.seeds = "sphere 0 20 10 8";
    d.set_tracks(d.run_tracking(Progress::none()));
    dynamic_cast<FaSliceLayer&>(d.layers()[0]).edit().index = 3;
    wb.save_session(dir / "s.json");
  }
  Workbench wb;
  wb.load_session(dir / "s.json");
  auto* d = dynamic_cast<DtiDocument*>(wb.workspace(WorkspaceKind::mol).documents.at(0).get());
  ASSERT_NE(d, nullptr);
  EXPECT_DOUBLE_EQ(d->tracking.fa_threshold, 0.25);
  EXPECT_DOUBLE_EQ(d->tracking.max_angle_deg, 30);
  EXPECT_EQ(d->seeds, "sphere 0 20 10 8");
  ASSERT_NE(d->tracks(), nullptr);
  DtiDocument fresh(d->shared_volume());
  fresh.tracking = d->tracking;
  fresh.seeds = d->seeds;
  fresh.set_tracks(fresh.run_tracking(Progress::none()));
  EXPECT_EQ(d->tracks()->points.size(), fresh.tracks()->points.size());
  EXPECT_EQ(dynamic_cast<FaSliceLayer&>(d->layers()[0]).slice_index(), 3);
}

TEST(DtiDocument, AttachedTracksComeFromTheFileAndAreSavedByName) {
  Workbench wb;
  DtiDocument& d = open_small64d(wb);
  d.set_tracks(d.run_tracking(Progress::none()));
  const auto trk = test::out_dir("dti_document") / "tracks.trk";
  io::dti::write_trk(trk, *d.tracks());
  const std::size_t points = d.tracks()->points.size();
  DtiDocument other(d.shared_volume());
  other.attach_tracks(trk);
  ASSERT_NE(other.tracks(), nullptr);
  EXPECT_EQ(other.tracks()->points.size(), points);
  EXPECT_EQ(other.settings()["tracks"], std::filesystem::absolute(trk).string());
  EXPECT_THROW(other.attach_tracks(test::out_dir("dti_document") / "missing.trk"), Error);
  EXPECT_EQ(other.tracks()->points.size(), points);  // unchanged
}

TEST(DtiDocument, BadSettingsAreRefusedAndLeaveTheDocumentAsItWas) {
  Workbench wb;
  DtiDocument& d = open_small64d(wb);
  EXPECT_THROW(d.apply_settings(json{{"tracking", {{"seeds", "cube 1 2 3"}}}}), Error);
  EXPECT_THROW(d.apply_settings(json{{"tracking", {{"fa_threshold", 3.0}}}}), Error);
  EXPECT_THROW(d.apply_settings(json{{"layers", json::array({json{{"type", "cartoon"}}})}}), Error);
  EXPECT_EQ(d.seeds, "fa 0.2");
  EXPECT_DOUBLE_EQ(d.tracking.fa_threshold, 0.2);
  EXPECT_EQ(d.layers().size(), 2u);
}

// dipy's EuDX tracks of small_25 shown over their own DWI, fitted on open: a track file opened
// in the workbench attaches to the DTI volume, as a trajectory attaches to its structure.
TEST(DtiDocument, ATrackFileOpensOntoTheVolume) {
  Workbench wb;
  EXPECT_THROW(wb.open(test::shared_data("dti/dipy_small_25/EuDX_small_25.trk")), Error);  // no volume yet
  Document& opened = wb.open(test::shared_data("dti/dipy_small_25/small_25.nii.gz"));
  auto& d = dynamic_cast<DtiDocument&>(opened);
  EXPECT_EQ(d.volume().grid.dims, (std::array<int, 3>{10, 8, 2}));
  Document& same = wb.open(test::shared_data("dti/dipy_small_25/EuDX_small_25.trk"));
  EXPECT_EQ(&same, &d);
  ASSERT_NE(d.tracks(), nullptr);
  EXPECT_EQ(d.tracks()->track_count(), 60u);
  EXPECT_EQ(d.tracks()->points.size(), 228u);
  EXPECT_EQ(dynamic_cast<FibresLayer&>(d.layers()[1]).batches().tubelets.size(), 1u);
}
