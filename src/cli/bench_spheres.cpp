// tessera bench spheres: impostor spheres against tessellated spheres of the same scene, one run.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "tessera/core/status.hpp"
#include "tessera/io/mol/structure.hpp"
#include "tessera/mol/structure/color_scheme.hpp"
#include "tessera/render/context.hpp"
#include "tessera/render/gl.hpp"
#include "tessera/render/renderer.hpp"

namespace tessera::cli {

namespace {

// Icosphere of unit radius, `level` times subdivided (level 2: 320 triangles, 162 vertices).
void icosphere(int level, std::vector<glm::vec3>& v, std::vector<std::uint32_t>& t) {
  const float g = (1.0f + std::sqrt(5.0f)) / 2.0f;
  v = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0}, {0, -1, g}, {0, 1, g}, {0, -1, -g}, {0, 1, -g},
       {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
  for (auto& p : v) p = glm::normalize(p);
  t = {0, 11, 5, 0, 5, 1, 0, 1, 7, 0, 7, 10, 0, 10, 11, 1, 5, 9, 5, 11, 4, 11, 10, 2, 10, 7, 6, 7, 1, 8,
       3, 9, 4, 3, 4, 2, 3, 2, 6, 3, 6, 8, 3, 8, 9, 4, 9, 5, 2, 4, 11, 6, 2, 10, 8, 6, 7, 9, 8, 1};
  for (int l = 0; l < level; ++l) {
    std::map<std::uint64_t, std::uint32_t> mid;
    auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
      std::uint64_t k = (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b);
      auto it = mid.find(k);
      if (it != mid.end()) return it->second;
      v.push_back(glm::normalize(v[a] + v[b]));
      return mid[k] = std::uint32_t(v.size() - 1);
    };
    std::vector<std::uint32_t> next;
    for (std::size_t i = 0; i < t.size(); i += 3) {
      std::uint32_t a = t[i], b = t[i + 1], c = t[i + 2], ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      next.insert(next.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
    }
    t.swap(next);
  }
}

double time_frames(const std::function<void()>& draw, int frames) {
  draw();
  glFinish();
  auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < frames; ++i) draw();
  glFinish();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() / std::max(frames, 1);
}

}  // namespace

void register_bench_spheres(CLI::App& bench, CommandContext& ctx) {
  struct Args { std::string file, size = "1920x1080", gl; int frames = 10, level = 2; bool json = false; };
  auto a = std::make_shared<Args>();
  auto* cmd = bench.add_subcommand("spheres", "Spacefill: raycast impostors vs tessellated icospheres, same scene, one run");
  cmd->add_option("structure", a->file, "Structure file (PDB, mmCIF, ...)")->required();
  cmd->add_option("--size", a->size, "WIDTHxHEIGHT")->capture_default_str();
  cmd->add_option("--frames", a->frames, "Timed frames per variant")->capture_default_str();
  cmd->add_option("--level", a->level, "Icosphere subdivision level (2 = 320 triangles per atom)")->capture_default_str();
  cmd->add_option("--gl", a->gl, "egl (default) or osmesa");
  cmd->add_flag("--json", a->json, "One JSON object on stdout");
  cmd->callback([a, &ctx] {
    try {
      int w = 0, h = 0;
      if (std::sscanf(a->size.c_str(), "%dx%d", &w, &h) != 2 || w <= 0 || h <= 0) throw CLI::ValidationError("--size", "expected WIDTHxHEIGHT");
      auto mol = io::read_structure(a->file, {.detect_bonds = false, .compute_secondary = false});
      auto ctx_gl = render::create_headless_context(a->gl.empty() ? std::nullopt : render::parse_backend(a->gl));
      render::Renderer renderer;
      render::Framebuffer fb(w, h);
      Bounds b;
      for (auto& p : mol.positions) b.add(glm::dvec3(p));
      const glm::dvec3 origin = b.center();
      auto colors = mol::color_atoms(mol, {});
      std::vector<glm::vec4> cr(mol.atom_count());
      for (std::size_t i = 0; i < cr.size(); ++i) cr[i] = glm::vec4(glm::vec3(glm::dvec3(mol.positions[i]) - origin), mol.radius[i]);
      render::GpuSpheres spheres;
      spheres.upload({.origin = origin, .center_radius = cr, .colors = colors});
      std::vector<glm::vec3> uv;
      std::vector<std::uint32_t> ut;
      icosphere(a->level, uv, ut);
      std::vector<glm::vec3> pos, nrm;
      std::vector<std::uint32_t> tri;
      std::vector<Rgba> vcol;
      pos.reserve(cr.size() * uv.size());
      for (std::size_t i = 0; i < cr.size(); ++i) {
        auto base = std::uint32_t(pos.size());
        for (auto& p : uv) { pos.push_back(glm::vec3(cr[i]) + p * cr[i].w); nrm.push_back(p); vcol.push_back(colors[i]); }
        for (auto k : ut) tri.push_back(base + k);
      }
      render::GpuMesh mesh;
      mesh.upload({.origin = origin, .positions = pos, .normals = nrm, .triangles = tri, .vertex_colors = vcol});
      Camera cam;
      b.add(b.lo - 2.0);
      b.add(b.hi + 2.0);
      cam.fit(b);
      double imp = time_frames([&] { auto f = renderer.begin(fb, cam, pack_rgba(255, 255, 255)); renderer.draw(f, spheres, {}); cam.orbit(0.001, 0); }, a->frames);
      render::MeshStyle ms{.smooth = true, .color_source = render::ColorSource::vertex, .offset_for_lines = false};
      double tes = time_frames([&] { auto f = renderer.begin(fb, cam, pack_rgba(255, 255, 255)); renderer.draw(f, mesh, ms); cam.orbit(0.001, 0); }, a->frames);
      nlohmann::json j = {{"atoms", mol.atom_count()}, {"width", w}, {"height", h}, {"frames", a->frames},
                          {"impostor_ms_per_frame", imp}, {"tessellated_ms_per_frame", tes},
                          {"tessellated_triangles", tri.size() / 3}, {"device", ctx_gl->description()}};
      if (a->json) std::printf("%s\n", j.dump(2).c_str());
      else std::printf("%zu atoms at %dx%d: impostors %.1f ms/frame, tessellated (level %d, %zu triangles) %.1f ms/frame (%s)\n",
                       mol.atom_count(), w, h, imp, a->level, tri.size() / 3, tes, ctx_gl->description().c_str());
    } catch (const Error& e) {
      std::fprintf(stderr, "tessera: error: %s\n", e.what());
      ctx.exit_code = 1;
    }
  });
}

}  // namespace tessera::cli
