#pragma once
// GLSL programs built from shaders/<domain>/<name>.<stage>.glsl (embedded at build time, or read
// from $TESSERA_SHADER_DIR). `#include "common/x.glsl"` lines are expanded; compile errors name
// the file and line: "shaders/mol/sphere.frag.glsl:12: error: ...". Each stage file is compiled
// after `#version 330 core` and `#define TESSERA_VERTEX_SHADER` (GEOMETRY, FRAGMENT), so a shared
// snippet can carry both sides of a stage interface.
#include <glm/glm.hpp>
#include <string>
#include <unordered_map>
#include <vector>

#include "tessera/render/gl_object.hpp"

namespace tessera::render {

/// Source text of one shader file by its path relative to shaders/, e.g. "mol/sphere.frag.glsl",
/// as the driver gets it: version and stage lines first, includes expanded.
std::string shader_source(const std::string& rel_path);
/// Every shader file known to the build (for the validation test).
std::vector<std::string> shader_files();

class Program {
 public:
  /// `name` is "<domain>/<name>"; stages that exist (.vert, .geom, .frag) are compiled and linked.
  explicit Program(const std::string& name);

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
  GlObject<GlKind::program> id_;
  mutable std::unordered_map<std::string, int> uniforms_;
};

/// Compiles one stage file; throws tessera::Error with the located message. Returns the GL name.
unsigned compile_shader_file(const std::string& rel_path);

}  // namespace tessera::render
