// tessera render, tessera info, tessera bench render.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "tessera/app/headless.hpp"
#include "tessera/app/mesh_document.hpp"
#include "tessera/app/molecule_document.hpp"
#include "tessera/app/workbench.hpp"
#include "tessera/core/status.hpp"
#include "tessera/io/atomic_file.hpp"
#include "tessera/io/input_file.hpp"
#include "tessera/io/png.hpp"
#include "tessera/io/session_file.hpp"

namespace tessera::cli {

namespace {

/// Largest image side `--size` accepts, pixels (the session reader uses the same bound).
constexpr int kMaxImageSide = 16384;

void parse_size(const std::string& s, int& w, int& h) {
  if (s.empty()) return;
  auto side = [&](std::string_view t, int& out) {
    long long v = 0;
    if (t.empty() || t.size() > 6) return false;
    for (char c : t) {
      if (c < '0' || c > '9') return false;
      v = v * 10 + (c - '0');
    }
    out = int(v);
    return v >= 1 && v <= kMaxImageSide;
  };
  const auto x = s.find('x');
  if (x == std::string::npos || !side(std::string_view(s).substr(0, x), w) || !side(std::string_view(s).substr(x + 1), h))
    throw CLI::ValidationError("--size", "expected WIDTHxHEIGHT with sides from 1 to " + std::to_string(kMaxImageSide) + " pixels, got \"" +
                                             io::shorten_for_message(s) + "\"");
}

/// Every file a session reads (the session itself, its documents and trajectories), to refuse an
/// output that would overwrite one of them.
std::vector<std::filesystem::path> session_inputs(const std::filesystem::path& session) {
  std::vector<std::filesystem::path> files{session};
  const nlohmann::json s = io::read_session_file(session);
  const auto dir = std::filesystem::absolute(session).parent_path();
  for (const char* ws : {"fe", "mol"}) {
    if (!s.contains(ws) || !s[ws].contains("documents")) continue;
    for (const auto& d : s[ws]["documents"])
      for (const char* key : {"path", "trajectory"})
        if (d.contains(key) && d[key].is_string()) {
          std::filesystem::path p = d[key].get<std::string>();
          files.push_back(p.is_relative() ? dir / p : p);
        }
  }
  return files;
}

std::optional<render::Backend> parse_gl(const std::string& gl) {
  if (gl.empty()) return std::nullopt;
  auto b = render::parse_backend(gl);
  if (!b || *b == render::Backend::window) throw CLI::ValidationError("--gl", "headless backends are egl and osmesa, got \"" + gl + "\"");
  return b;
}

template <class F>
void guarded(CommandContext& ctx, const std::string& subject, F&& f) {
  try {
    f();
  } catch (...) {
    std::fprintf(stderr, "tessera: error: %s\n", io::user_message(std::current_exception(), subject).c_str());
    ctx.exit_code = 1;
  }
}

/// `tessera info SESSION.json`: what the session holds, loaded as the workbench would (no GL).
void print_session_info(const std::string& file, bool as_json) {
  app::Workbench wb;
  wb.load_session(file);
  nlohmann::json docs = nlohmann::json::array();
  std::size_t count = 0;
  for (auto ws : {app::WorkspaceKind::fe, app::WorkspaceKind::mol})
    for (const auto& d : wb.workspace(ws).documents) {
      docs.push_back({{"workspace", app::to_string(ws)}, {"path", d->path.string()}, {"kind", d->kind()}, {"summary", d->summary()}});
      ++count;
    }
  const Bounds b = wb.bounds();
  nlohmann::json j = {{"file", file}, {"kind", "session"}, {"workspace", app::to_string(wb.active_kind())},
                      {"viewport", {wb.viewport_width, wb.viewport_height}}, {"documents", docs}};
  if (!b.empty()) j["bounds"] = {{b.lo.x, b.lo.y, b.lo.z}, {b.hi.x, b.hi.y, b.hi.z}};
  if (as_json) {
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << file << ": session, " << count << " document(s), workspace " << app::to_string(wb.active_kind()) << ", viewport "
            << wb.viewport_width << "x" << wb.viewport_height << "\n";
  for (const auto& d : docs)
    std::cout << "  " << d["workspace"].get<std::string>() << ": " << d["path"].get<std::string>() << ": " << d["kind"].get<std::string>()
              << ", " << d["summary"].get<std::string>() << "\n";
}

}  // namespace

void register_render_commands(CLI::App& app, CommandContext& ctx) {
  struct RenderArgs { std::string session, out, size, gl; };
  auto args = std::make_shared<RenderArgs>();
  auto* render = app.add_subcommand("render", "Render a session headlessly to PNG (same code path as the GUI frame)");
  render->add_option("session", args->session, "Session file (.json)")->required();
  render->add_option("-o,--output", args->out, "Output PNG")->required();
  render->add_option("--size", args->size, "WIDTHxHEIGHT (default: the session's viewport)");
  render->add_option("--gl", args->gl, "Headless backend: egl (default) or osmesa");
  render->callback([args, &ctx] {
    app::HeadlessOptions o;
    parse_size(args->size, o.width, o.height);
    o.backend = parse_gl(args->gl);
    guarded(ctx, args->session, [&] {
      io::refuse_overwriting_input(args->out, session_inputs(args->session));
      auto t0 = std::chrono::steady_clock::now();
      Image img = app::render_session(args->session, o);
      io::write_png(args->out, img);
      double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      std::fprintf(stderr, "tessera: wrote %s (%dx%d) in %.0f ms\n", args->out.c_str(), img.width, img.height, ms);
    });
  });

  struct InfoArgs { std::string file; bool json = false; };
  auto iargs = std::make_shared<InfoArgs>();
  auto* info = app.add_subcommand("info", "Print what a file holds (counts, bounds)");
  info->add_option("file", iargs->file, "Mesh, FE deck, structure or session")->required();
  info->add_flag("--json", iargs->json, "One JSON object on stdout");
  info->callback([iargs, &ctx] {
    guarded(ctx, iargs->file, [&] {
      if (std::filesystem::path(iargs->file).extension() == ".json") {
        print_session_info(iargs->file, iargs->json);
        return;
      }
      auto doc = app::open_document(iargs->file);
      Bounds b = doc->bounds();
      nlohmann::json j = {{"file", iargs->file}, {"kind", doc->kind()}, {"summary", doc->summary()}};
      if (!b.empty()) j["bounds"] = {{b.lo.x, b.lo.y, b.lo.z}, {b.hi.x, b.hi.y, b.hi.z}};
      if (auto* m = dynamic_cast<app::MeshDocument*>(doc.get())) {
        j["nodes"] = m->model().node_count();
        j["shells"] = m->model().shell_count();
        j["parts"] = m->model().part_count();
      } else if (auto* mol = dynamic_cast<app::MoleculeDocument*>(doc.get())) {
        j["atoms"] = mol->molecule().atom_count();
        j["residues"] = mol->molecule().residue_count();
        j["chains"] = mol->molecule().chain_count();
        j["bonds"] = mol->molecule().bonds.size();
      }
      if (iargs->json) {
        std::cout << j.dump(2) << "\n";
      } else {
        std::cout << iargs->file << ": " << doc->kind() << ", " << doc->summary() << "\n";
      }
    });
  });

  struct BenchArgs { std::string target, size = "1920x1080", gl; int frames = 30; bool json = false, play = false; };
  auto bargs = std::make_shared<BenchArgs>();
  auto* bench = app.add_subcommand("bench", "Benchmarks");
  bench->require_subcommand(1);
  register_bench_spheres(*bench, ctx);
  auto* brender = bench->add_subcommand("render", "ms per frame of a session or file, headless");
  brender->add_option("target", bargs->target, "Session (.json) or a file to show with default representations")->required();
  brender->add_option("--size", bargs->size, "WIDTHxHEIGHT")->capture_default_str();
  brender->add_option("--frames", bargs->frames, "Frames to time after the first")->capture_default_str();
  brender->add_option("--gl", bargs->gl, "egl (default) or osmesa");
  brender->add_flag("--json", bargs->json, "One JSON object on stdout");
  brender->add_flag("--play", bargs->play, "Step every trajectory one frame per timed frame (layers rebuild as in playback)");
  brender->callback([bargs, &ctx] {
    int w = 0, h = 0;
    parse_size(bargs->size, w, h);
    auto backend = parse_gl(bargs->gl);
    guarded(ctx, bargs->target, [&] {
      app::Workbench wb;
      if (bargs->target.ends_with(".json")) {
        wb.load_session(bargs->target);
      } else {
        wb.open(bargs->target);
        wb.camera().set_view(StandardView::front);
        wb.fit_view();
      }
      auto r = app::bench_render(wb, w, h, bargs->frames, backend, bargs->play);
      if (bargs->json) {
        std::cout << nlohmann::json{{"target", bargs->target}, {"width", w}, {"height", h}, {"frames", r.frames},
                                    {"first_frame_ms", r.first_frame_ms}, {"ms_per_frame", r.ms_per_frame}, {"play", bargs->play}, {"device", r.device}}.dump(2) << "\n";
      } else {
        std::printf("%s %dx%d: first frame %.1f ms, %.2f ms/frame over %d frames (%s)\n", bargs->target.c_str(), w, h,
                    r.first_frame_ms, r.ms_per_frame, r.frames, r.device.c_str());
      }
    });
  });
}

}  // namespace tessera::cli
