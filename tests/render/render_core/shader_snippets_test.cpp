// The shared shader snippets (shaders/common): each compiles on its own in every stage, on each
// backend's driver and in glslang (the Khronos reference compiler); the passes take the camera
// and the impostor set-up from them instead of declaring their own; an error inside a snippet
// names the snippet; TESSERA_SHADER_DIR overrides snippets as it does passes.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "run_command.hpp"
#include "tessera/core/status.hpp"
#include "tessera/render/context.hpp"
#include "tessera/render/gl.hpp"
#include "tessera/render/renderer.hpp"
#include "tessera/render/shader.hpp"
#include "test_paths.hpp"

using namespace tessera;
using namespace tessera::render;
namespace fs = std::filesystem;

namespace {

const char* const kStages[] = {"vert", "geom", "frag"};

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> snippets() {
  std::vector<std::string> v;
  for (const auto& f : shader_files())
    if (f.starts_with("common/")) v.push_back(f);
  return v;
}

std::string stem(const std::string& snippet) { return fs::path(snippet).stem().string(); }

std::vector<std::string> alone_files() {
  std::vector<std::string> v;
  for (const char* stage : kStages) {
    v.push_back(std::string("alone/all.") + stage + ".glsl");
    for (const auto& s : snippets()) v.push_back("alone/" + stem(s) + "." + stage + ".glsl");
  }
  return v;
}

// A copy of shaders/ with, per stage, a file that includes only one snippet (for each snippet) and
// one that includes them all, used through TESSERA_SHADER_DIR for as long as the object lives.
class ShaderDirOverride {
 public:
  explicit ShaderDirOverride(const std::string& name) : dir_(test::out_dir("shaders_" + name)) {
    fs::remove_all(dir_);
    fs::copy(TESSERA_SHADER_SOURCE_DIR, dir_, fs::copy_options::recursive);
    fs::create_directories(dir_ / "alone");
    for (const char* stage : kStages) {
      std::ofstream all(dir_ / "alone" / (std::string("all.") + stage + ".glsl"));
      all << "#include \"common/impostor.glsl\"\n";  // first: it carries an #extension line
      for (const auto& s : snippets()) {
        std::ofstream f(dir_ / "alone" / (stem(s) + "." + stage + ".glsl"));
        f << "#include \"" << s << "\"\n";
        all << "#include \"" << s << "\"\n";  // a second inclusion is expanded once
      }
    }
    for (const auto& f : alone_files()) {
      std::ofstream out(dir_ / f, std::ios::app);
      if (f.ends_with(".geom.glsl")) out << "layout(points) in;\nlayout(points, max_vertices = 1) out;\n";
      out << "void main() {}\n";
    }
    setenv("TESSERA_SHADER_DIR", dir_.c_str(), 1);
  }
  ~ShaderDirOverride() { unsetenv("TESSERA_SHADER_DIR"); }
  const fs::path& dir() const { return dir_; }

 private:
  fs::path dir_;
};


}  // namespace

class Snippets : public ::testing::TestWithParam<Backend> {};

TEST_P(Snippets, EachCompilesAloneInEveryStage) {
  auto ctx = create_headless_context(GetParam());
  ASSERT_GE(snippets().size(), 3u) << "camera, lighting and impostor are embedded";
  ShaderDirOverride shaders(std::string("alone_") + to_string(GetParam()));
  for (const auto& f : alone_files()) {
    unsigned s = 0;
    EXPECT_NO_THROW(s = compile_shader_file(f)) << f;
    glDeleteShader(s);
  }
}

TEST(Shaders, EveryStageAndSnippetPassesGlslang) {
  ASSERT_TRUE(fs::exists("/usr/bin/glslangValidator")) << "glslang-tools (scripts/install-deps.sh)";
  const fs::path out = test::out_dir("glslang");
  ShaderDirOverride shaders("glslang");
  std::vector<std::string> files = alone_files();
  for (const auto& f : shader_files())
    if (!f.starts_with("common/")) files.push_back(f);
  ASSERT_GE(files.size(), 16u);
  for (const auto& f : files) {
    // glslang takes the stage from the extension: "mol/sphere.frag.glsl" -> "mol_sphere.frag".
    std::string name = f.substr(0, f.size() - 5);
    std::replace(name.begin(), name.end(), '/', '_');
    std::ofstream(out / name) << shader_source(f);
    auto r = test::run_command("/usr/bin/glslangValidator '" + (out / name).string() + "'");
    EXPECT_EQ(r.rc, 0) << f << ":\n" << r.out << r.err;
  }
}

// Shape 8 of docs/style.md: the passes keep only their own proxy and intersection.
TEST(Shaders, PassesTakeCameraAndImpostorSetUpFromTheSnippets) {
  for (const auto& f : shader_files()) {
    const std::string raw = read_text(fs::path(TESSERA_SHADER_SOURCE_DIR) / f);
    if (f != "common/camera.glsl") {
      EXPECT_EQ(raw.find("uniform mat4 u_model_view"), std::string::npos) << f << " declares the camera itself";
      EXPECT_EQ(raw.find("uniform mat4 u_proj"), std::string::npos) << f << " declares the camera itself";
    }
    if (f != "common/impostor.glsl") {
      EXPECT_EQ(raw.find("gl_FragDepth"), std::string::npos) << f << " writes depth itself";
      EXPECT_EQ(raw.find("v_ray_"), std::string::npos) << f << " sets up rays itself";
    }
    if (f.ends_with(".vert.glsl")) {
      EXPECT_NE(shader_source(f).find("uniform mat4 u_model_view;"), std::string::npos) << f << " lacks common/camera.glsl";
    }
  }
  for (const char* pass : {"mol/sphere", "mol/cylinder", "mol/torus", "mol/spherical_triangle"}) {
    const std::string p(pass);
    EXPECT_NE(shader_source(p + ".vert.glsl").find("void impostor_emit("), std::string::npos) << p;
    EXPECT_NE(shader_source(p + ".frag.glsl").find("void impostor_write("), std::string::npos) << p;
  }
  EXPECT_EQ(shader_source("mol/sphere.vert.glsl").rfind("#version 330 core\n#define TESSERA_VERTEX_SHADER 1\n", 0), 0u);
  EXPECT_EQ(shader_source("mol/sphere.frag.glsl").rfind("#version 330 core\n#define TESSERA_FRAGMENT_SHADER 1\n", 0), 0u);
}

TEST(Shaders, IncludeInsideAConditionalIsRefused) {
  ShaderDirOverride shaders("include_in_conditional");
  std::ofstream(shaders.dir() / "alone" / "conditional.vert.glsl") << "#ifdef X\n#include \"common/camera.glsl\"\n#endif\nvoid main() {}\n";
  try {
    shader_source("alone/conditional.vert.glsl");
    FAIL() << "an #include inside #ifdef was expanded";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("shaders/alone/conditional.vert.glsl:2: #include inside #if", 0), 0u) << e.what();
  }
}

TEST(Shaders, ErrorInASnippetNamesTheSnippetAndLine) {
  auto ctx = create_headless_context(Backend::egl);
  ShaderDirOverride shaders("broken_snippet");
  const fs::path snippet = shaders.dir() / "common" / "impostor.glsl";
  const std::string text = read_text(snippet);
  const int lines = int(std::count(text.begin(), text.end(), '\n'));
  std::ofstream(snippet, std::ios::app) << "this is not glsl;\n";
  try {
    Renderer r;
    FAIL() << "broken snippet compiled";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    EXPECT_EQ(m.rfind("shaders/common/impostor.glsl:" + std::to_string(lines + 1) + ":", 0), 0u) << m;
  }
}

INSTANTIATE_TEST_SUITE_P(Headless, Snippets, ::testing::Values(Backend::egl, Backend::osmesa),
                         [](const auto& info) { return std::string(to_string(info.param)); });
