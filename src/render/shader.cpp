#include "tessera/render/shader.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <regex>
#include <sstream>
#include <string_view>

#include <glm/gtc/type_ptr.hpp>

#include "tessera/core/status.hpp"
#include "tessera/render/gl.hpp"

namespace tessera::render {
namespace detail {
extern const std::pair<std::string_view, std::string_view> kEmbeddedShaders[];
extern const int kEmbeddedShaderCount;
}  // namespace detail

namespace {

std::optional<std::string_view> embedded(const std::string& rel) {
  for (int i = 0; i < detail::kEmbeddedShaderCount; ++i)
    if (detail::kEmbeddedShaders[i].first == rel) return detail::kEmbeddedShaders[i].second;
  return std::nullopt;
}

const char* override_dir() {
  const char* dir = std::getenv("TESSERA_SHADER_DIR");
  return dir && *dir ? dir : nullptr;
}

std::string read_raw(const std::string& rel) {
  if (const char* dir = override_dir()) {
    std::ifstream in(std::filesystem::path(dir) / rel);
    if (!in) throw Error(StatusCode::io_error, "shaders/" + rel + ": not found in TESSERA_SHADER_DIR=" + dir);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
  if (auto text = embedded(rel)) return std::string(*text);
  throw Error(StatusCode::internal, "shaders/" + rel + ": no such shader in this build");
}

bool shader_exists(const std::string& rel) {
  if (const char* dir = override_dir()) return std::filesystem::exists(std::filesystem::path(dir) / rel);
  return embedded(rel).has_value();
}

// Expands #include lines, recording which file each source-string number stands for so that a
// compile error can be reported against the right file. A file is expanded once per stage (as
// with #pragma once), so a pass may include what one of its includes includes. Includes are
// expanded before the GLSL preprocessor runs, so one inside #if/#ifdef would put the #line that
// follows it into a skipped block and misnumber every later error: that is refused.
void expand(const std::string& rel, std::string& out, std::vector<std::string>& files, int depth) {
  if (depth > 8) throw Error(StatusCode::internal, "shaders/" + rel + ": #include nested too deeply");
  if (std::find(files.begin(), files.end(), rel) != files.end()) return;
  int index = int(files.size());
  files.push_back(rel);
  std::istringstream in(read_raw(rel));
  std::string line;
  int n = 0, open_conditionals = 0;
  out += "#line 1 " + std::to_string(index) + "\n";
  static const std::regex include_re(R"(^\s*#\s*include\s+"([^"]+)\"\s*$)"), if_re(R"(^\s*#\s*if(n?def)?\b.*)"),
      endif_re(R"(^\s*#\s*endif\b.*)");
  std::smatch m;
  while (std::getline(in, line)) {
    ++n;
    if (std::regex_match(line, m, include_re)) {
      if (open_conditionals > 0)
        throw Error(StatusCode::internal, "shaders/" + rel + ":" + std::to_string(n) + ": #include inside #if/#ifdef; include at the top level");
      expand(m[1].str(), out, files, depth + 1);
      out += "#line " + std::to_string(n + 1) + " " + std::to_string(index) + "\n";
      continue;
    }
    if (std::regex_match(line, if_re)) ++open_conditionals;
    if (std::regex_match(line, endif_re)) --open_conditionals;
    out += line + "\n";
  }
}

struct Stage {
  const char* suffix;
  GLenum type;
  const char* define;  // lets a snippet hold both sides of a stage interface (common/impostor.glsl)
};
constexpr Stage kStages[] = {{".vert.glsl", GL_VERTEX_SHADER, "TESSERA_VERTEX_SHADER"},
                             {".geom.glsl", GL_GEOMETRY_SHADER, "TESSERA_GEOMETRY_SHADER"},
                             {".frag.glsl", GL_FRAGMENT_SHADER, "TESSERA_FRAGMENT_SHADER"}};

const Stage* stage_of(const std::string& rel) {
  for (const Stage& s : kStages)
    if (rel.ends_with(s.suffix)) return &s;
  return nullptr;
}

struct ExpandedSource {
  std::string text;
  std::vector<std::string> files;  // by #line source-string number
};

ExpandedSource expand_file(const std::string& rel) {
  ExpandedSource e{"#version 330 core\n", {}};
  if (const Stage* s = stage_of(rel)) e.text += std::string("#define ") + s->define + " 1\n";
  expand(rel, e.text, e.files, 0);
  return e;
}

// Mesa and NVIDIA write "0:12(5): error: ..." or "0(12) : error ..."; map the first line to a file.
std::string located_message(const std::string& log, const std::vector<std::string>& files) {
  std::string first = log.substr(0, log.find('\n'));
  std::smatch m;
  static const std::regex mesa(R"(^(\d+):(\d+)\(\d+\):\s*(.*)$)"), nv(R"(^(\d+)\((\d+)\)\s*:\s*(.*)$)");
  if (std::regex_match(first, m, mesa) || std::regex_match(first, m, nv)) {
    std::size_t idx = std::stoul(m[1].str());
    std::string file = idx < files.size() ? files[idx] : files.front();
    return "shaders/" + file + ":" + m[2].str() + ": " + m[3].str();
  }
  return "shaders/" + files.front() + ": " + first;
}

GlObject<GlKind::shader> compile_stage(const std::string& rel) {
  const Stage* stage = stage_of(rel);
  if (!stage) throw Error(StatusCode::internal, "shaders/" + rel + ": unknown stage (expected .vert/.geom/.frag.glsl)");
  ExpandedSource src = expand_file(rel);
  auto shader = GlObject<GlKind::shader>::adopt(glCreateShader(stage->type));
  const char* p = src.text.c_str();
  glShaderSource(shader.id(), 1, &p, nullptr);
  glCompileShader(shader.id());
  GLint ok = 0;
  glGetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint len = 0;
    glGetShaderiv(shader.id(), GL_INFO_LOG_LENGTH, &len);
    std::string log(std::size_t(std::max(len, 1)), '\0');
    glGetShaderInfoLog(shader.id(), len, nullptr, log.data());
    throw Error(StatusCode::internal, located_message(log, src.files));
  }
  return shader;
}

}  // namespace

std::string shader_source(const std::string& rel_path) { return expand_file(rel_path).text; }

std::vector<std::string> shader_files() {
  std::vector<std::string> v;
  for (int i = 0; i < detail::kEmbeddedShaderCount; ++i) v.emplace_back(detail::kEmbeddedShaders[i].first);
  return v;
}

unsigned compile_shader_file(const std::string& rel) { return compile_stage(rel).release(); }

Program::Program(const std::string& name) {
  std::vector<GlObject<GlKind::shader>> stages;  // deleted when linked or when a stage fails
  for (const Stage& s : kStages)
    if (shader_exists(name + s.suffix)) stages.push_back(compile_stage(name + s.suffix));
  if (stages.empty()) throw Error(StatusCode::internal, "shaders/" + name + ": no stages found");
  for (const auto& s : stages) glAttachShader(id_.id(), s.id());
  glLinkProgram(id_.id());
  GLint ok = 0;
  glGetProgramiv(id_.id(), GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[1024] = {};
    glGetProgramInfoLog(id_.id(), sizeof log, nullptr, log);
    std::string first(log);
    throw Error(StatusCode::internal, "shaders/" + name + ": link failed: " + first.substr(0, first.find('\n')));
  }
}

void Program::use() const { glUseProgram(id_.id()); }

int Program::uniform(const char* name) const {
  auto it = uniforms_.find(name);
  if (it != uniforms_.end()) return it->second;
  int loc = glGetUniformLocation(id_.id(), name);
  uniforms_.emplace(name, loc);
  return loc;
}

void Program::set(const char* n, int v) const { glUniform1i(uniform(n), v); }
void Program::set(const char* n, float v) const { glUniform1f(uniform(n), v); }
void Program::set(const char* n, const glm::vec2& v) const { glUniform2fv(uniform(n), 1, glm::value_ptr(v)); }
void Program::set(const char* n, const glm::vec3& v) const { glUniform3fv(uniform(n), 1, glm::value_ptr(v)); }
void Program::set(const char* n, const glm::vec4& v) const { glUniform4fv(uniform(n), 1, glm::value_ptr(v)); }
void Program::set(const char* n, const glm::mat3& m) const { glUniformMatrix3fv(uniform(n), 1, GL_FALSE, glm::value_ptr(m)); }
void Program::set(const char* n, const glm::mat4& m) const { glUniformMatrix4fv(uniform(n), 1, GL_FALSE, glm::value_ptr(m)); }

}  // namespace tessera::render
