// The CLI on bad input and dangerous outputs: output equal to an input is refused by every writing
// subcommand, a failed read writes nothing, `info` reads sessions, absurd sizes are usage errors,
// and damaged files give one located line and exit 1 (or the unchanged result) from `fe check`,
// `fe convert` and `render`. TESSERA_TEST_EXE runs the same checks against another binary.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>

#include "../../unit/fe_io/mutations.hpp"
#include "run_command.hpp"
#include "tessera/io/atomic_file.hpp"

using namespace tessera;
using namespace tessera::test;
namespace fs = std::filesystem;

namespace {

std::string tessera_exe() {
  const char* e = std::getenv("TESSERA_TEST_EXE");
  return "'" + (e && *e ? std::string(e) : test::exe().string()) + "'";
}
fs::path fresh(const std::string& sub) {
  auto d = out_dir("cli_hardening") / sub;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
std::string q(const fs::path& p) { return "'" + p.string() + "'"; }
std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}
void put(const fs::path& p, const std::string& s) { std::ofstream(p, std::ios::binary) << s; }
std::string session_for(const fs::path& mesh) {
  return R"({"format": "tessera-session", "version": 1, "workspace": "fe", "viewport": {"width": 64, "height": 48},
             "camera": {"view": "iso", "fit": true}, "fe": {"documents": [{"path": ")" + mesh.string() + R"("}]}})";
}
/// Exit 1 and exactly one line "tessera: error: ...NAME[:line:col | : byte N]: what".
bool one_located_error(const CommandResult& r, const std::string& name) {
  const std::regex form("tessera: error: [^\n]*" + name + "(:[0-9]+:[0-9]+|: byte [0-9]+|:[0-9]+)?: [^\n]+\n");
  return r.rc == 1 && std::regex_match(r.err, form);
}
bool only_located_warnings(const std::string& err) {
  static const std::regex line("tessera: warning: [^:\n]+:[0-9]+:[0-9]+: [^\n]+");
  std::size_t pos = 0;
  while (pos < err.size()) {
    const auto e = err.find('\n', pos);
    if (!std::regex_match(err.substr(pos, e - pos), line)) return false;
    pos = e == std::string::npos ? err.size() : e + 1;
  }
  return true;
}

}  // namespace

TEST(CliHardening, OutputEqualToAnInputIsRefusedByEveryWritingSubcommand) {
  const auto d = fresh("same");
  fs::copy_file(shared_data("fe/pynastran__a101x.dat"), d / "d.bdf");
  fs::copy_file(shared_data("fe/cgal__mech-holes-shark.off"), d / "m.off");
  fs::create_symlink(d / "d.bdf", d / "link.bdf");
  put(d / "s.json", session_for(d / "m.off"));
  const std::string deck = slurp(d / "d.bdf"), mesh = slurp(d / "m.off"), session = slurp(d / "s.json");
  for (const std::string& cmd : {" fe convert " + q(d / "d.bdf") + " " + q(d / "d.bdf"),
                                 " fe convert " + q(d / "d.bdf") + " " + q(d / "d.bdf") + " --to stl",
                                 " fe convert " + q(d / "d.bdf") + " " + q(d / "link.bdf"),
                                 " render " + q(d / "s.json") + " -o " + q(d / "s.json") + " --gl osmesa",
                                 " render " + q(d / "s.json") + " -o " + q(d / "m.off") + " --gl osmesa",
                                 " " + q(d / "s.json") + " --gl osmesa --frames 1 --screenshot " + q(d / "s.json")}) {
    SCOPED_TRACE(cmd);
    const auto r = run_command(tessera_exe() + cmd);
    EXPECT_EQ(r.rc, 1) << r.err;
    EXPECT_NE(r.err.find("refusing to overwrite"), std::string::npos) << r.err;
  }
  EXPECT_EQ(slurp(d / "d.bdf"), deck);
  EXPECT_EQ(slurp(d / "m.off"), mesh);
  EXPECT_EQ(slurp(d / "s.json"), session);
}

TEST(CliHardening, AFailedReadWritesNoOutput) {
  const auto d = fresh("noout");
  put(d / "empty.bdf", "");
  put(d / "out.bdf", "keep me\n");
  for (const char* in : {"empty.bdf", "missing.bdf"}) {
    const auto r = run_command(tessera_exe() + " fe convert " + q(d / in) + " " + q(d / "out.bdf"));
    EXPECT_TRUE(one_located_error(r, in)) << r.err;
    EXPECT_EQ(slurp(d / "out.bdf"), "keep me\n");
  }
  const auto r = run_command(tessera_exe() + " fe convert " + q(d / "empty.bdf") + " " + q(d / "out.bdf"));
  EXPECT_NE(r.err.find("no FE data found (the file is empty)"), std::string::npos) << r.err;
  for (const auto& e : fs::directory_iterator(d)) EXPECT_FALSE(io::is_atomic_temp_name(e.path().filename().string())) << e.path();
}

TEST(CliHardening, InfoReadsASession) {
  const auto d = fresh("info");
  put(d / "s.json", session_for(shared_data("fe/cgal__mech-holes-shark.off")));
  const auto r = run_command(tessera_exe() + " info " + q(d / "s.json"));
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.out.find("session, 1 document(s), workspace fe, viewport 64x48"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("5246 nodes, 10192 shells"), std::string::npos) << r.out;
}

TEST(CliHardening, AbsurdRenderSizesAreUsageErrors) {
  for (const char* size : {"100abcx10", "99999999999x10", "0x10", "10x-5", "16385x10", "1e3x10"}) {
    const auto r = run_command(tessera_exe() + " render x.json -o y.png --size " + size);
    EXPECT_EQ(r.rc, 2) << size << ": " << r.err;
  }
}

TEST(CliHardening, ResourceBombsFailFastWithOneLine) {
  const auto d = fresh("bombs");
  put(d / "bomb.off", "OFF\n100000 100000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  put(d / "neg.off", "OFF\n-1 1 0\n");
  put(d / "cr.off", "OFF\r3 1 0\r0 0 0\r1 0 0\r0 1 0\r3 0 1 2\r");
  std::string deep(100000, '{');
  put(d / "deep.json", deep + std::string(100000, '}'));
  put(d / "vp.json", R"({"format": "tessera-session", "version": 1, "viewport": {"width": 2147483647, "height": 2147483647}})");
  for (const char* f : {"bomb.off", "neg.off"}) EXPECT_TRUE(one_located_error(run_command(tessera_exe() + " fe check " + q(d / f)), f)) << f;
  const auto cr = run_command(tessera_exe() + " fe check " + q(d / "cr.off"));
  EXPECT_EQ(cr.rc, 0) << cr.err;
  EXPECT_NE(cr.out.find("nodes 3, shells 1"), std::string::npos) << cr.out;
  for (const char* f : {"deep.json", "vp.json"}) {
    const auto r = run_command(tessera_exe() + " render " + q(d / f) + " -o " + q(d / "x.png") + " --gl osmesa");
    EXPECT_TRUE(one_located_error(r, f)) << f << ": " << r.err;
  }
}

TEST(CliHardening, DamagedDecksThroughFeCheckAndFeConvert) {
  const auto d = fresh("mut_fe");
  const std::string deck = slurp(shared_data("fe/pynastran__a101x.dat"));
  put(d / "a101x.dat", deck);
  const auto check0 = run_command(tessera_exe() + " fe check " + q(d / "a101x.dat"));
  ASSERT_TRUE(check0.rc == 0 || check0.rc == 3) << check0.err;  // 3: a hard quality limit is violated (a101x has one)
  ASSERT_EQ(run_command(tessera_exe() + " fe convert " + q(d / "a101x.dat") + " " + q(d / "good.off")).rc, 0);
  const std::string converted0 = slurp(d / "good.off");
  std::map<std::string, int> outcomes;
  int n = 0;
  for (const auto& m : mutations(deck, 3, 99)) {
    SCOPED_TRACE(m.label);
    put(d / "a101x.dat", m.text);
    const auto c = run_command(tessera_exe() + " fe check " + q(d / "a101x.dat"));
    const fs::path out = d / ("out" + std::to_string(n++) + ".off");
    const auto v = run_command(tessera_exe() + " fe convert " + q(d / "a101x.dat") + " " + q(out));
    if (one_located_error(c, "a101x.dat")) {
      ++outcomes["located error"];
      EXPECT_TRUE(one_located_error(v, "a101x.dat")) << v.err;
      EXPECT_FALSE(fs::exists(out)) << "a failed read writes nothing";
    } else if ((c.rc == 0 || c.rc == 3) && c.out == check0.out && only_located_warnings(c.err)) {
      ++outcomes[c.err.empty() ? "unchanged" : "unchanged, warned"];
      EXPECT_EQ(v.rc, 0) << v.err;
      EXPECT_EQ(slurp(out), converted0);
    } else if (m.kind == "truncate" && (c.rc == 0 || c.rc == 3) && !c.err.empty() && only_located_warnings(c.err)) {
      ++outcomes["cut short, warned"];
    } else if (m.kind == "del_line" && (c.rc == 0 || c.rc == 3)) {
      ++outcomes["one entity removed"];  // a valid deck without that card
    } else {
      ADD_FAILURE() << "rc " << c.rc << "\nstdout:\n" << c.out << "\nstderr:\n" << c.err;
    }
  }
  for (const auto& [k, count] : outcomes) std::cout << "cli fe check/convert: " << k << " " << count << "\n";
}

TEST(CliHardening, DamagedMeshesThroughRender) {
  const auto d = fresh("mut_render");
  const std::string off = slurp(shared_data("fe/cgal__mech-holes-shark.off"));
  put(d / "shark.off", off);
  put(d / "s.json", session_for(d / "shark.off"));
  ASSERT_EQ(run_command(tessera_exe() + " render " + q(d / "s.json") + " -o " + q(d / "good.png") + " --gl osmesa").rc, 0);
  const std::string png0 = slurp(d / "good.png");
  std::map<std::string, int> outcomes;
  for (const auto& m : mutations(off, 2, 7)) {
    SCOPED_TRACE(m.label);
    put(d / "shark.off", m.text);
    fs::remove(d / "x.png");
    const auto r = run_command(tessera_exe() + " render " + q(d / "s.json") + " -o " + q(d / "x.png") + " --gl osmesa");
    if (one_located_error(r, "shark.off")) {
      ++outcomes["located error"];
      EXPECT_FALSE(fs::exists(d / "x.png"));
    } else if (r.rc == 0 && slurp(d / "x.png") == png0) {
      ++outcomes["unchanged"];
    } else {
      ADD_FAILURE() << "rc " << r.rc << "\nstderr:\n" << r.err;
    }
  }
  for (const auto& [k, count] : outcomes) std::cout << "cli render: " << k << " " << count << "\n";
}
