// The fuzz corpora of the FE, mesh and session targets (tests/fuzz/corpus/<target>/) replayed with
// the normal library: every kept input gives a model or a located tessera error, never a crash or a
// library exception.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "tessera/io/atomic_file.hpp"
#include "tessera/io/fe/fe_io.hpp"
#include "tessera/io/session_file.hpp"
#include "test_paths.hpp"

using namespace tessera;

namespace {

int replay(const std::string& target, const std::function<void(const std::string&, const std::string&)>& parse) {
  static const std::regex located("^[^:]+(:[0-9]+:[0-9]+|: byte [0-9]+|:[0-9]+)?: .+");
  int files = 0;
  const auto dir = test::source_dir("tests/fuzz/corpus/" + target);
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    SCOPED_TRACE(e.path().string());
    ++files;
    const std::string name = e.path().filename().string();
    try {
      parse(io::read_file(e.path()), name);
    } catch (const Error& x) {
      EXPECT_TRUE(std::string(x.what()).rfind(name, 0) == 0 && std::regex_match(std::string(x.what()), located)) << x.what();
    } catch (const std::exception& x) {
      ADD_FAILURE() << "library exception: " << x.what();
    }
  }
  return files;
}

}  // namespace

TEST(CorpusReplay, DeckAndMeshTargets) {
  const std::pair<const char*, io::FeFormat> targets[] = {
      {"nastran", io::FeFormat::nastran}, {"lsdyna", io::FeFormat::lsdyna}, {"abaqus", io::FeFormat::abaqus}, {"mesh_off", io::FeFormat::off},
      {"mesh_obj", io::FeFormat::obj},    {"mesh_ply", io::FeFormat::ply},  {"mesh_stl", io::FeFormat::stl}};
  for (auto [target, format] : targets) {
    const io::FeFormat f = format;
    EXPECT_GE(replay(target, [&](const std::string& bytes, const std::string& name) {
                const auto r = io::parse_fe_text(bytes, f, name);
                if (f == io::FeFormat::nastran || f == io::FeFormat::lsdyna || f == io::FeFormat::abaqus) (void)io::format_fe_model(r.model, f);
              }),
              1)
        << target;
  }
}

TEST(CorpusReplay, SessionTarget) {
  EXPECT_GE(replay("session", [](const std::string& text, const std::string& name) { io::parse_session_text(text, name); }), 2);
}

TEST(CorpusReplay, SeedMeshesReadAsExpected) {
  // The hand-made seeds are valid files: their models are known.
  auto read = [](const char* rel, io::FeFormat f) { return io::parse_fe_model(io::read_file(test::source_dir(std::string("tests/fuzz/corpus/") + rel)), f, rel); };
  EXPECT_EQ(read("mesh_off/tetra.off", io::FeFormat::off).shell_count(), 4u);
  EXPECT_EQ(read("mesh_off/cr_colour.off", io::FeFormat::off).shell_count(), 1u);
  EXPECT_EQ(read("mesh_obj/quad.obj", io::FeFormat::obj).shell_count(), 2u);
  EXPECT_EQ(read("mesh_ply/tri_binary.ply", io::FeFormat::ply).node_count(), 3u);
  EXPECT_EQ(read("mesh_stl/two_binary.stl", io::FeFormat::stl).node_count(), 4u) << "shared corners merged";
  EXPECT_EQ(read("mesh_stl/tri_ascii.stl", io::FeFormat::stl).shell_count(), 1u);
}
