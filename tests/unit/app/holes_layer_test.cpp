// The holes layer: detection with the session's parameters, a hole the user rejects leaves the
// hole count and comes back when restored, and the choice survives a session round trip and a
// re-detection; a malformed "rejected_loops" is refused with the key named.
#include <gtest/gtest.h>

#include <algorithm>

#include "tessera/app/layers/holes_layer.hpp"
#include "tessera/app/layers/registry.hpp"
#include "tessera/app/mesh_document.hpp"
#include "tessera/app/workbench.hpp"
#include "tessera/core/status.hpp"
#include "test_paths.hpp"

using namespace tessera;
using namespace tessera::app;

namespace {

HolesLayer& holes_of(MeshDocument& d) {
  if (auto* l = d.layers().find_as<HolesLayer>()) return *l;
  return static_cast<HolesLayer&>(d.layers().add(make_mesh_layer("holes", d)));
}

}  // namespace

TEST(HolesLayer, RejectRestoreAndRoundTrip) {
  const auto dir = test::out_dir("holes_layer");
  Workbench wb;
  auto& d = dynamic_cast<MeshDocument&>(wb.open(test::shared_data("fe/pynastran__W1000BOstat.dat")));
  HolesLayer& layer = holes_of(d);
  ASSERT_EQ(layer.require_holes().hole_count, 18);
  const fe::BoundaryLoop first = *std::find_if(layer.require_holes().loops.begin(), layer.require_holes().loops.end(),
                                               [](const fe::BoundaryLoop& l) { return l.kind == fe::LoopClass::hole; });
  layer.set_rejected(first, true);
  const fe::HoleResult& after = layer.require_holes();
  EXPECT_EQ(after.hole_count, 17);
  int rejected = 0;
  for (const auto& l : after.loops) rejected += l.kind == fe::LoopClass::rejected;
  EXPECT_EQ(rejected, 1);
  EXPECT_TRUE(layer.is_rejected(first));

  wb.save_session(dir / "holes.json");
  Workbench again;
  again.load_session(dir / "holes.json");
  auto& e = dynamic_cast<MeshDocument&>(*again.workspace(WorkspaceKind::fe).documents.at(0));
  HolesLayer& reloaded = holes_of(e);
  EXPECT_EQ(reloaded.require_holes().hole_count, 17) << reloaded.settings().dump();
  EXPECT_TRUE(reloaded.is_rejected(first));

  reloaded.set_rejected(first, false);
  EXPECT_EQ(reloaded.require_holes().hole_count, 18);
  EXPECT_FALSE(reloaded.settings().contains("rejected_loops"));
}

TEST(HolesLayer, AMalformedRejectedListIsRefusedWithItsKey) {
  Workbench wb;
  auto& d = dynamic_cast<MeshDocument&>(wb.open(test::shared_data("fe/pynastran__a101x.dat")));
  HolesLayer& layer = holes_of(d);
  try {
    layer.apply_settings({{"rejected_loops", "all"}});
    FAIL() << "accepted a string";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("rejected_loops"), std::string::npos) << e.what();
  }
  EXPECT_THROW(layer.apply_settings({{"rejected_loops", {1.5}}}), Error);
  EXPECT_EQ(layer.require_holes().hole_count, 0);  // nothing changed
}
