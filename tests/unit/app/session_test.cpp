// Session files: everything the user set survives save/load, unknown keys are kept, paths are
// relative to the session file, bad content is refused without changing the open workbench.
#include <gtest/gtest.h>

#include <fstream>

#include "tessera/app/molecule_document.hpp"
#include "tessera/app/workbench.hpp"
#include "tessera/core/status.hpp"
#include "tessera/io/session_file.hpp"
#include "test_paths.hpp"

using namespace tessera;
using namespace tessera::app;
namespace fs = std::filesystem;
using nlohmann::json;

TEST(Session, RoundTripKeepsSettingsCameraAndUnknownKeys) {
  auto dir = test::out_dir("session");
  fs::copy_file(test::shared_data("mol/pdb/1crn.pdb"), dir / "1crn.pdb", fs::copy_options::overwrite_existing);
  json s = {{"format", "tessera-session"}, {"version", 1}, {"workspace", "mol"},
            {"plugin_state", {{"answer", 42}}},
            {"camera", {{"target", {1, 2, 3}}, {"distance", 55.5}, {"rotation", {1, 0, 0, 0}}, {"fov_y_deg", 25}, {"projection", "orthographic"}}},
            {"mol", {{"documents", {{{"path", "1crn.pdb"}, {"note", "keep me"},
                                     {"representations", {{{"type", "sas"}, {"selection", "protein"}, {"color", "chain"}, {"probe_radius", 1.2}}}}}}}}}};
  std::ofstream(dir / "in.json") << s.dump();
  Workbench wb;
  wb.load_session(dir / "in.json");
  EXPECT_EQ(wb.active_kind(), WorkspaceKind::mol);
  EXPECT_EQ(wb.camera().projection, Projection::orthographic);
  EXPECT_DOUBLE_EQ(wb.camera().distance, 55.5);
  auto& doc = dynamic_cast<MoleculeDocument&>(*wb.workspace(WorkspaceKind::mol).documents.at(0));
  ASSERT_EQ(doc.atom_layers().size(), 1u);
  EXPECT_EQ(doc.atom_layers()[0]->representation().style, AtomStyle::sas);
  EXPECT_FLOAT_EQ(doc.atom_layers()[0]->representation().probe_radius, 1.2f);
  fs::create_directories(dir / "sub");
  wb.save_session(dir / "sub" / "out.json");
  json out = io::read_session_file(dir / "sub" / "out.json");
  EXPECT_EQ(out["plugin_state"]["answer"], 42);
  EXPECT_EQ(out["mol"]["documents"][0]["note"], "keep me");
  EXPECT_EQ(out["mol"]["documents"][0]["path"], "../1crn.pdb");
  EXPECT_EQ(out["mol"]["documents"][0]["representations"][0]["color"], "chain");
  Workbench again;
  again.load_session(dir / "sub" / "out.json");
  EXPECT_DOUBLE_EQ(again.camera().target.y, 2.0);
  EXPECT_EQ(again.workspace(WorkspaceKind::mol).documents.size(), 1u);
}

TEST(Session, BadContentLeavesWorkbenchUntouched) {
  auto dir = test::out_dir("session");
  Workbench wb;
  wb.open(test::shared_data("mol/pdb/1crn.pdb"));
  std::ofstream(dir / "bad.json") << R"({"format": "tessera-session", "version": 1, "workspace": "mol",
     "mol": {"documents": [{"path": ")" << test::shared_data("mol/pdb/1crn.pdb").string()
                                   << R"(", "representations": [{"type": "spacefill", "selection": "resid 1 to"}]}]}})";
  EXPECT_THROW(wb.load_session(dir / "bad.json"), Error);
  EXPECT_EQ(wb.workspace(WorkspaceKind::mol).documents.size(), 1u);
  std::ofstream(dir / "notsession.json") << R"({"hello": 1})";
  EXPECT_THROW(wb.load_session(dir / "notsession.json"), Error);
}
