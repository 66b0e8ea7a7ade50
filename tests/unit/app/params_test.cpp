// Parameters declared once: every field of every table survives the session JSON and the CLI,
// out-of-range values are refused naming the key, the docs table is the generated one, and a
// saved session keeps every representation field (uniform_color was once lost from it).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "run_command.hpp"
#include "tessera/app/layers/quality_layer.hpp"
#include "tessera/app/layers/surface_layer.hpp"
#include "tessera/app/mesh_document.hpp"
#include "tessera/app/molecule_document.hpp"
#include "tessera/app/param_tables.hpp"
#include "tessera/app/workbench.hpp"
#include "tessera/core/status.hpp"
#include "tessera/io/params_json.hpp"
#include "test_paths.hpp"

using namespace tessera;
using namespace tessera::app;
using nlohmann::json;

namespace {

/// A value of the field that is not its default and lies inside its range, chosen without
/// looking at how the tables read or write (so a key that is not read back shows).
FieldValue other_value(const FieldInfo& f, const FieldValue& def) {
  const double lo = std::isfinite(f.range.lo) ? f.range.lo : -1e3, hi = std::isfinite(f.range.hi) ? f.range.hi : 1e3;
  switch (f.kind) {
    case FieldKind::flag: return !std::get<bool>(def);
    case FieldKind::integer: {
      const auto d = std::get<std::int64_t>(def);
      return d + 3 <= hi ? d + 3 : d - 1;
    }
    case FieldKind::real: {
      double v = lo + 0.37 * (hi - lo);
      return v == std::get<double>(def) ? lo + 0.61 * (hi - lo) : v;
    }
    case FieldKind::text: return std::get<std::string>(def) + "_other";
    case FieldKind::choice: return (std::get<std::int64_t>(def) + 1) % f.choices.count;
    case FieldKind::color: return std::int64_t(pack_rgba(12, 34, 56, 78)) == std::get<std::int64_t>(def)
                                      ? std::int64_t(pack_rgba(1, 2, 3)) : std::int64_t(pack_rgba(12, 34, 56, 78));
    case FieldKind::optional_real:
      return std::get<std::optional<double>>(def) ? std::optional<double>() : std::optional<double>(0.25 * (lo + hi) + 0.5);
    case FieldKind::integer_list: return std::vector<std::int64_t>{7, -3, 12};
  }
  return def;
}

std::string shell_quote(const std::string& s) { return "'" + s + "'"; }

}  // namespace

TEST(Params, EveryFieldOfEveryTable_RoundTripsThroughSessionJson) {
  ASSERT_GE(app::all_param_tables().size(), 4u);
  for (const FieldList* table : app::all_param_tables()) {
    auto object = table->make_default();
    for (const FieldInfo& f : table->fields()) {
      const FieldValue v = other_value(f, table->default_value(f));
      check_value(f, v);
      f.set(object.get(), v);
    }
    json j;
    io::write_fields(*table, object.get(), j);
    auto back = table->make_default();
    io::read_fields(*table, j, back.get(), "test");
    for (const FieldInfo& f : table->fields()) {
      EXPECT_NE(format_value(f, f.get(back.get())), format_value(f, table->default_value(f))) << table->name() << "." << f.key;
      EXPECT_EQ(f.get(back.get()), f.get(object.get())) << table->name() << "." << f.key << " " << j[f.key].dump();
    }
  }
}

TEST(Params, EveryFieldOfEveryTable_RoundTripsThroughTheCli) {
  for (const FieldList* table : app::all_param_tables()) {
    auto object = table->make_default();
    std::string cmd = test::tessera_cmd() + " params " + table->name();
    for (const FieldInfo& f : table->fields()) {
      const FieldValue v = other_value(f, table->default_value(f));
      f.set(object.get(), v);
      std::string flag = "--";
      for (const char* c = f.key; *c; ++c) flag += *c == '_' ? '-' : *c;  // the documented spelling
      cmd += " " + flag + " " + shell_quote(format_value(f, v));
    }
    const auto r = test::run_command(cmd);
    ASSERT_EQ(r.rc, 0) << cmd << "\n" << r.err;
    auto back = table->make_default();
    io::read_fields(*table, json::parse(r.out), back.get(), "cli");
    for (const FieldInfo& f : table->fields())
      EXPECT_EQ(f.get(back.get()), f.get(object.get())) << table->name() << "." << f.key << "\n" << cmd;
  }
}

TEST(Params, OutOfRangeValues_AreRefusedNamingTheKey) {
  int checked = 0;
  for (const FieldList* table : app::all_param_tables())
    for (const FieldInfo& f : table->fields()) {
      if (f.kind != FieldKind::real && f.kind != FieldKind::integer) continue;
      const double bad = std::isfinite(f.range.hi) ? f.range.hi + 1 : f.range.lo - 1;
      if (!std::isfinite(bad)) continue;
      auto object = table->make_default();
      const std::string before = format_value(f, f.get(object.get()));
      try {
        io::read_fields(*table, json{{f.key, bad}}, object.get(), "session: " + table->name());
        ADD_FAILURE() << table->name() << "." << f.key << " accepted " << bad;
      } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("\"" + std::string(f.key) + "\""), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("session: " + table->name()), std::string::npos) << e.what();
      }
      EXPECT_EQ(format_value(f, f.get(object.get())), before) << "a refused value must change nothing";
      const auto r = test::run_command(test::tessera_cmd() + " params " + table->name() + " --" +
                                       [&] { std::string s; for (const char* c = f.key; *c; ++c) s += *c == '_' ? '-' : *c; return s; }() +
                                       " " + std::to_string(bad));
      EXPECT_EQ(r.rc, 2) << f.key;
      EXPECT_NE(r.err.find("\"" + std::string(f.key) + "\""), std::string::npos) << r.err;
      ++checked;
    }
  EXPECT_GE(checked, 8);
  // Wrong JSON types and unknown names are refused the same way.
  AtomRepresentation rep;
  EXPECT_THROW(io::read_fields(atom_representation_fields, json{{"type", "cartoonish"}}, rep), Error);
  EXPECT_THROW(io::read_fields(atom_representation_fields, json{{"visible", 1}}, rep), Error);
  EXPECT_THROW(io::read_fields(atom_representation_fields, json{{"uniform_color", {1, 2}}}, rep), Error);
  EXPECT_THROW(io::read_fields(atom_representation_fields, json{{"uniform_color", {1, 2, 300}}}, rep), Error);
}

TEST(Params, DocsTable_IsTheGeneratedOne) {
  std::ifstream in(test::source_dir("docs/parameters.md"));
  ASSERT_TRUE(in) << "docs/parameters.md";
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string doc = ss.str(), begin = "<!-- generated: tessera params --markdown -->\n", end = "<!-- end generated -->";
  const auto a = doc.find(begin), b = doc.find(end);
  ASSERT_NE(a, std::string::npos);
  ASSERT_NE(b, std::string::npos);
  EXPECT_EQ(doc.substr(a + begin.size(), b - a - begin.size()), app::param_tables_markdown())
      << "regenerate with: build/tessera params --markdown";
}

TEST(Params, DefaultsInTheTableAreTheStructsOwn) {
  // The table reads its defaults from a default-constructed struct; spot-check against the
  // values docs/session.md and the thesis give.
  const AtomRepresentation rep;
  EXPECT_EQ(format_value(*atom_representation_fields.find("uniform_color"), atom_representation_fields.default_value(
                                                                                *atom_representation_fields.find("uniform_color"))),
            "#c8c8c8ff");
  EXPECT_EQ(std::get<double>(atom_representation_fields.default_value(*atom_representation_fields.find("probe_radius"))), 1.4);
  EXPECT_EQ(rep.probe_radius, 1.4f);
}

TEST(Session, KeepsUniformColorAndEveryRepresentationField) {
  auto dir = test::out_dir("params_session");
  app::Workbench wb;
  auto& mol = dynamic_cast<app::MoleculeDocument&>(wb.open(test::shared_data("mol/pdb/1crn.pdb")));
  AtomRepresentation want;
  want.style = AtomStyle::ball_and_stick;
  want.selection = "protein and name CA";
  want.color = mol::ColorScheme::uniform;
  want.uniform_color = pack_rgba(10, 200, 30, 128);
  want.radius_scale = 1.75f;
  want.probe_radius = 1.1f;
  want.bond_radius = 0.33f;
  want.ball_scale = 0.4f;
  want.visible = false;
  mol.atom_layers().at(0)->apply_settings(io::write_fields(atom_representation_fields, want));
  auto& mesh = dynamic_cast<app::MeshDocument&>(wb.open(test::shared_data("fe/cgal__mech-holes-shark.off")));
  app::MeshRepresentation& m = mesh.surface().representation();
  m.smooth = true;
  m.show_edges = false;
  m.color_by = app::MeshColorBy::uniform;
  m.color = pack_rgba(1, 2, 3, 4);
  m.edge_color = pack_rgba(5, 6, 7, 8);
  m.edge_width_px = 2.5f;
  mesh.surface().touch();
  mesh.set_parts({.hidden = {3, 4}, .isolated = {1}});
  app::QualitySettings& q = mesh.quality_colors().params();
  q.metric = fe::Metric::skew;
  q.range_lo = 0.125;
  q.range_hi = 0.75;
  q.highlight_failing = false;
  mesh.quality_colors().set_visible(true);
  for (const char* overlay : {"warp_diagonals", "boundary_edges", "nonmanifold_edges"}) mesh.layers().find(overlay)->set_visible(true);
  auto profile = mesh.quality_profile();
  profile[fe::Metric::skew].hard_max = 0.9;
  mesh.set_quality_profile(profile);
  const app::MeshRepresentation mesh_want = m;
  const app::QualitySettings quality_want = q;
  const app::PartFilter parts_want = mesh.parts();
  wb.save_session(dir / "s.json");

  app::Workbench again;
  again.load_session(dir / "s.json");
  app::MoleculeDocument* mol2 = nullptr;
  app::MeshDocument* mesh2 = nullptr;
  for (auto kind : {app::WorkspaceKind::fe, app::WorkspaceKind::mol})
    for (auto& d : again.workspace(kind).documents) {
      if (auto* p = dynamic_cast<app::MoleculeDocument*>(d.get())) mol2 = p;
      if (auto* p = dynamic_cast<app::MeshDocument*>(d.get())) mesh2 = p;
    }
  ASSERT_TRUE(mol2 && mesh2);
  ASSERT_EQ(mol2->atom_layers().size(), 1u);
  const AtomRepresentation& got = mol2->atom_layers()[0]->representation();
  EXPECT_EQ(got.uniform_color, want.uniform_color);
  for (const FieldInfo& f : atom_representation_fields.fields())
    EXPECT_EQ(f.get(&got), f.get(&want)) << f.key;
  for (const FieldInfo& f : mesh_representation_fields.fields())
    EXPECT_EQ(f.get(&mesh2->surface().representation()), f.get(&mesh_want)) << f.key;
  for (const FieldInfo& f : quality_layer_fields.fields())
    EXPECT_EQ(f.get(&mesh2->quality_colors().params()), f.get(&quality_want)) << f.key;
  for (const FieldInfo& f : part_filter_fields.fields())
    EXPECT_EQ(f.get(&mesh2->parts()), f.get(&parts_want)) << f.key;
  EXPECT_TRUE(mesh2->quality_colors().visible());
  for (const char* overlay : {"warp_diagonals", "boundary_edges", "nonmanifold_edges"}) EXPECT_TRUE(mesh2->layers().find(overlay)->visible()) << overlay;
  EXPECT_EQ(mesh2->quality_profile(), mesh.quality_profile());
}
