#pragma once
// GLSL programs built from shaders/<domain>/<name>.<stage>.glsl (embedded at build time, or read
// from $TESSERA_SHADER_DIR). `#include "common/x.glsl"` lines are expanded; compile errors name
// the file and line: "shaders/mol/sphere.frag.glsl:12: error: ...".
#include <glm/glm.hpp>
#include <string>
#include <unordered_map>
#include <vector>

namespace tessera::render {

/// Source text of one shader file by its path relative to shaders/, e.g. "mol/sphere.frag.glsl".
std::string shader_source(const std::string& rel_path);
/// Every shader file known to the build (for the validation test).
std::vector<std::string> shader_files();

class Program {
 public:
  /// `name` is "<domain>/<name>"; stages that exist (.vert, .geom, .frag) are compiled and linked.
  explicit Program(const std::string& name);
  ~Program();
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;

  void use() const;
  int uniform(const char* name) const;  // cached; -1 when the driver optimised it away
  void set(const char* name, int v) const;
  void set(const char* name, float v) const;
  void set(const char* name, const glm::vec2& v) const;
  void set(const char* name, const glm::vec3& v) const;
  void set(const char* name, const glm::vec4& v) const;
  void set(const char* name, const glm::mat3& m) const;
  void set(const char* name, const glm::mat4& m) const;

 private:
  unsigned id_ = 0;
  mutable std::unordered_map<std::string, int> uniforms_;
};

/// Compiles one stage file; throws tessera::Error with the located message. Returns the GL name.
unsigned compile_shader_file(const std::string& rel_path);

}  // namespace tessera::render
