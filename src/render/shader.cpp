#include "tessera/render/shader.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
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

std::string read_raw(const std::string& rel) {
  if (const char* dir = std::getenv("TESSERA_SHADER_DIR"); dir && *dir) {
    std::ifstream in(std::filesystem::path(dir) / rel);
    if (!in) throw Error(StatusCode::io_error, "shaders/" + rel + ": not found in TESSERA_SHADER_DIR=" + dir);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
  for (int i = 0; i < detail::kEmbeddedShaderCount; ++i)
    if (detail::kEmbeddedShaders[i].first == rel) return std::string(detail::kEmbeddedShaders[i].second);
  throw Error(StatusCode::internal, "shaders/" + rel + ": no such shader in this build");
}

// Expands #include lines, recording which file each source-string number stands for so that a
// compile error can be reported against the right file.
void expand(const std::string& rel, std::string& out, std::vector<std::string>& files, int depth) {
  if (depth > 8) throw Error(StatusCode::internal, "shaders/" + rel + ": #include nested too deeply");
  int index = int(files.size());
  files.push_back(rel);
  std::istringstream in(read_raw(rel));
  std::string line;
  int n = 0;
  out += "#line 1 " + std::to_string(index) + "\n";
  static const std::regex include_re(R"(^\s*#include\s+"([^"]+)\"\s*$)");
  std::smatch m;
  while (std::getline(in, line)) {
    ++n;
    if (std::regex_match(line, m, include_re)) {
      expand(m[1].str(), out, files, depth + 1);
      out += "#line " + std::to_string(n + 1) + " " + std::to_string(index) + "\n";
    } else {
      out += line + "\n";
    }
  }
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

}  // namespace

std::string shader_source(const std::string& rel_path) {
  std::string out = "#version 330 core\n";
  std::vector<std::string> files;
  expand(rel_path, out, files, 0);
  return out;
}

std::vector<std::string> shader_files() {
  std::vector<std::string> v;
  for (int i = 0; i < detail::kEmbeddedShaderCount; ++i) v.emplace_back(detail::kEmbeddedShaders[i].first);
  return v;
}

unsigned compile_shader_file(const std::string& rel) {
  GLenum type = rel.ends_with(".vert.glsl") ? GL_VERTEX_SHADER
              : rel.ends_with(".frag.glsl") ? GL_FRAGMENT_SHADER
              : rel.ends_with(".geom.glsl") ? GL_GEOMETRY_SHADER : 0;
  if (!type) throw Error(StatusCode::internal, "shaders/" + rel + ": unknown stage (expected .vert/.geom/.frag.glsl)");
  std::string src = "#version 330 core\n";
  std::vector<std::string> files;
  expand(rel, src, files, 0);
  GLuint s = glCreateShader(type);
  const char* p = src.c_str();
  glShaderSource(s, 1, &p, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint len = 0;
    glGetShaderiv(s, GL_INFO_LOG_LENGTH, &len);
    std::string log(std::size_t(std::max(len, 1)), '\0');
    glGetShaderInfoLog(s, len, nullptr, log.data());
    glDeleteShader(s);
    throw Error(StatusCode::internal, located_message(log, files));
  }
  return s;
}

static bool stage_exists(const std::string& rel) {
  if (const char* dir = std::getenv("TESSERA_SHADER_DIR"); dir && *dir)
    return std::filesystem::exists(std::filesystem::path(dir) / rel);
  for (int i = 0; i < detail::kEmbeddedShaderCount; ++i)
    if (detail::kEmbeddedShaders[i].first == rel) return true;
  return false;
}

Program::Program(const std::string& name) {
  std::vector<GLuint> stages;
  try {
    for (const char* stage : {".vert.glsl", ".geom.glsl", ".frag.glsl"})
      if (stage_exists(name + stage)) stages.push_back(compile_shader_file(name + stage));
  } catch (...) {
    for (GLuint s : stages) glDeleteShader(s);
    throw;
  }
  if (stages.empty()) throw Error(StatusCode::internal, "shaders/" + name + ": no stages found");
  id_ = glCreateProgram();
  for (GLuint s : stages) glAttachShader(id_, s);
  glLinkProgram(id_);
  for (GLuint s : stages) glDeleteShader(s);
  GLint ok = 0;
  glGetProgramiv(id_, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[1024] = {};
    glGetProgramInfoLog(id_, sizeof log, nullptr, log);
    glDeleteProgram(id_);
    std::string first(log);
    throw Error(StatusCode::internal, "shaders/" + name + ": link failed: " + first.substr(0, first.find('\n')));
  }
}

Program::~Program() {
  if (id_) glDeleteProgram(id_);
}

void Program::use() const { glUseProgram(id_); }

int Program::uniform(const char* name) const {
  auto it = uniforms_.find(name);
  if (it != uniforms_.end()) return it->second;
  int loc = glGetUniformLocation(id_, name);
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
