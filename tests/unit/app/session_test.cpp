// Session files: everything the user set survives save/load, unknown keys are kept, paths are
// relative to the session file, bad content is refused without changing the open workbench.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "tessera/app/layers/deviation_layer.hpp"
#include "tessera/app/mesh_document.hpp"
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

// The deviation layer's "reference": a deck relative to the session, read and measured on load,
// written back relative to the new session file. The current mesh is the 4 x 4 plane y = 0 of
// tests/sessions/data lifted to y = 0.5 (written here), so every node lies 0.5 from the reference.
TEST(Session, DeviationReferenceRoundTrip) {
  auto dir = test::case_dir("session");
  std::ifstream in(test::source_dir("tests/sessions/data/plane.off"));
  std::ostringstream lifted;
  std::string line;
  for (int i = 0; std::getline(in, line); ++i) {
    double x, y, z;
    if (i >= 2 && i < 27 && std::istringstream(line) >> x >> y >> z) lifted << x << ' ' << y + 0.5 << ' ' << z << '\n';
    else lifted << line << '\n';
  }
  std::ofstream(dir / "lifted.off") << lifted.str();
  fs::copy_file(test::source_dir("tests/sessions/data/plane.off"), dir / "plane.off", fs::copy_options::overwrite_existing);
  auto session = [&](const json& reference) {
    return json{{"format", "tessera-session"}, {"version", 1}, {"workspace", "fe"},
                {"fe", {{"documents", {{{"path", "lifted.off"}, {"layers", {{{"type", "deviation"}}}}, {"reference", reference}}}}}}};
  };
  std::ofstream(dir / "in.json") << session("plane.off").dump();
  Workbench wb;
  wb.load_session(dir / "in.json");
  auto& doc = dynamic_cast<MeshDocument&>(*wb.workspace(WorkspaceKind::fe).documents.at(0));
  auto* layer = doc.layers().find_as<DeviationLayer>();
  ASSERT_NE(layer, nullptr);
  EXPECT_TRUE(fs::equivalent(layer->reference_path(), dir / "plane.off"));
  ASSERT_TRUE(layer->result().has_value());
  EXPECT_NEAR(layer->result()->max, 0.5, 1e-9);
  EXPECT_NEAR(layer->result()->mean, 0.5, 1e-9);

  fs::create_directories(dir / "sub");
  wb.save_session(dir / "sub" / "out.json");
  const json out = io::read_session_file(dir / "sub" / "out.json");
  EXPECT_EQ(out["fe"]["documents"][0]["reference"], "../plane.off");
  Workbench again;
  again.load_session(dir / "sub" / "out.json");
  auto* back = dynamic_cast<MeshDocument&>(*again.workspace(WorkspaceKind::fe).documents.at(0)).layers().find_as<DeviationLayer>();
  ASSERT_NE(back, nullptr);
  ASSERT_TRUE(back->result().has_value());
  EXPECT_NEAR(back->result()->max, 0.5, 1e-9);

  // Errors name the key (and the file); the open workbench keeps its document.
  for (const auto& [bad, expect] : {std::pair{json(5), "\"reference\": expected the path of a deck, got 5"},
                                    std::pair{json("missing.off"), "missing.off"}}) {
    std::ofstream(dir / "bad.json") << session(bad).dump();
    try {
      wb.load_session(dir / "bad.json");
      ADD_FAILURE() << "loaded a session with \"reference\": " << bad.dump();
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("session: deviation: \"reference\""), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(expect), std::string::npos) << e.what();
    }
    EXPECT_EQ(wb.workspace(WorkspaceKind::fe).documents.size(), 1u);
  }
}
