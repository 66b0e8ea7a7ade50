// Mutation campaign over real decks and meshes (tests/unit/fe_io/mutations.hpp): every damaged file
// must give a located error, the unchanged model, or a warning the user can act on; never a crash,
// a library exception, an unlocated message or a silently different model. Prints the figures
// docs/reliability.md quotes.
#include <gtest/gtest.h>

#include <cstring>
#include <iostream>
#include <map>
#include <regex>

#include "mutations.hpp"
#include "tessera/io/atomic_file.hpp"
#include "tessera/io/fe/fe_io.hpp"
#include "test_paths.hpp"

using namespace tessera;

namespace {

std::uint64_t fingerprint(const fe::FeModel& m) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](std::uint64_t v) { h = (h ^ v) * 1099511628211ull; };
  for (std::size_t i = 0; i < m.node_count(); ++i) {
    mix(std::uint64_t(m.node_id(i)));
    const auto p = m.node_position(i);
    for (int k = 0; k < 3; ++k) { std::uint64_t b; std::memcpy(&b, &p[k], 8); mix(b); }
  }
  for (std::size_t s = 0; s < m.shell_count(); ++s) {
    mix(std::uint64_t(m.shell_id(s)));
    mix(std::uint64_t(m.shell_part(s)));
    for (auto c : m.shell_corners(s)) mix(std::uint64_t(std::int64_t(c)));
  }
  for (std::size_t p = 0; p < m.part_count(); ++p) mix(std::uint64_t(m.part(p).id));
  return h;
}

bool located(const std::string& msg, const std::string& name) {
  static const std::regex form("^[^:]+(:[0-9]+:[0-9]+|: byte [0-9]+|:[0-9]+)?: .+");
  return msg.rfind(name + ":", 0) == 0 && std::regex_match(msg, form);
}

struct Campaign {
  std::map<std::string, int> outcomes;  // class -> cases
  int cases = 0;
};
std::map<std::string, Campaign> g_figures;

struct Source {
  std::string reader;  // campaign row
  std::string name;    // file name the reader sees
  io::FeFormat format;
  std::string text;
  int per_kind;
  bool binary = false;
  bool counts = true;  // the format states its counts (OBJ and Abaqus do not): a valid prefix is then detectable
};

void run(const Source& src) {
  const auto original = io::parse_fe_text(src.text, src.format, src.name);
  ASSERT_TRUE(original.warnings.empty()) << original.warnings[0];
  const std::uint64_t good = fingerprint(original.model);
  Campaign& fig = g_figures[src.reader];
  for (const auto& m : test::mutations(src.text, src.per_kind, 0x7e55e4a + src.text.size(), src.binary)) {
    SCOPED_TRACE(src.name + ": " + m.label);
    ++fig.cases;
    std::string outcome;
    try {
      const auto r = io::parse_fe_text(m.text, src.format, src.name);
      const auto& mm = r.model;
      const bool fewer = mm.node_count() <= original.model.node_count() && mm.shell_count() <= original.model.shell_count();
      if (fingerprint(mm) == good) outcome = r.warnings.empty() ? "unchanged" : "unchanged, warned";
      else if (!r.warnings.empty() && m.kind == "truncate") outcome = "cut short, warned";
      else if (m.kind == "truncate" && !src.counts && fewer) outcome = "valid prefix";
      else if (m.kind == "del_line" && fewer && original.model.node_count() - mm.node_count() + original.model.shell_count() - mm.shell_count() <= 1)
        outcome = "one entity removed";
      else if (!src.counts && (m.kind == "dup_line" || m.kind == "del_line")) outcome = "valid file, other model";
      // A flipped bit in a binary float is another valid coordinate: nothing in the file can tell.
      else if (src.binary && m.kind == "flip" && mm.shell_count() == original.model.shell_count()) outcome = "valid file, other model";
      else ADD_FAILURE() << "silently different model: " << mm.node_count() << " nodes, " << mm.shell_count() << " shells (was "
                         << original.model.node_count() << ", " << original.model.shell_count() << ")";
      for (const auto& w : r.warnings) EXPECT_TRUE(located(w, src.name)) << w;
    } catch (const Error& e) {
      EXPECT_TRUE(located(e.what(), src.name)) << e.what();
      outcome = "located error";
    } catch (const std::exception& e) {
      ADD_FAILURE() << "library exception: " << e.what();
    }
    if (!outcome.empty()) ++fig.outcomes[outcome];
  }
}

std::string ascii_stl(const fe::FeModel& m) {
  std::string s = "solid shark\n";
  char b[128];
  for (std::size_t f = 0; f < m.shell_count(); ++f) {
    s += "  facet normal 0 0 1\n    outer loop\n";
    for (int k = 0; k < 3; ++k) {
      const auto p = m.node_position(std::size_t(m.shell_corners(f)[k]));
      std::snprintf(b, sizeof b, "      vertex %.9g %.9g %.9g\n", float(p.x), float(p.y), float(p.z));
      s += b;
    }
    s += "    endloop\n  endfacet\n";
  }
  return s + "endsolid shark\n";
}

}  // namespace

TEST(Mutation, NastranDecks) {
  run({"nastran", "a101x.dat", io::FeFormat::nastran, io::read_file(test::shared_data("fe/pynastran__a101x.dat")), 12});
  run({"nastran", "wingbox.bdf", io::FeFormat::nastran, io::read_file(test::shared_data("fe/pynastran__wingbox_stitched_together-000.bdf")), 4});
}

TEST(Mutation, LsDynaDeck) {
  run({"lsdyna", "beer_can.k", io::FeFormat::lsdyna, io::read_file(test::shared_data("fe/pydyna__beer_can_mesh.k")), 6});
}

TEST(Mutation, AbaqusDeck) {
  // No Abaqus deck among the real files: a101x written as Abaqus.
  const auto m = io::read_fe_model(test::shared_data("fe/pynastran__a101x.dat"));
  run({"abaqus", "a101x.inp", io::FeFormat::abaqus, io::format_fe_model(m, io::FeFormat::abaqus), 12, false, false});
}

TEST(Mutation, Meshes) {
  const std::string off = io::read_file(test::shared_data("fe/cgal__mech-holes-shark.off"));
  run({"off", "shark.off", io::FeFormat::off, off, 6});
  const auto m = io::parse_fe_model(off, io::FeFormat::off, "shark.off");
  const auto dir = test::out_dir("fe_io_mutation");
  for (auto [ext, f] : {std::pair{".obj", io::FeFormat::obj}, std::pair{".ply", io::FeFormat::ply}, std::pair{".stl", io::FeFormat::stl}}) {
    io::write_fe_model(m, dir / (std::string("shark") + ext));
    run({to_string(f), std::string("shark") + ext, f, io::read_file(dir / (std::string("shark") + ext)), f == io::FeFormat::stl ? 10 : 6,
         f == io::FeFormat::stl, f != io::FeFormat::obj});
  }
  run({"stl", "shark_ascii.stl", io::FeFormat::stl, ascii_stl(m), 6});
}

TEST(Mutation, ZzFigures) {
  // Printed for docs/reliability.md (the tests above ran first: gtest keeps file order).
  int total = 0;
  for (const auto& [reader, c] : g_figures) {
    std::cout << "mutation " << reader << ": " << c.cases << " cases:";
    for (const auto& [k, n] : c.outcomes) std::cout << " " << k << " " << n << ";";
    std::cout << "\n";
    total += c.cases;
  }
  std::cout << "mutation total: " << total << " cases\n";
  SUCCEED();
}
