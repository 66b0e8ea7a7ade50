// The workbench main loop: window, ImGui frame, viewport interaction, screenshots.
#include "tessera/render/gl.hpp"  // before GLFW: glad must declare GL first
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "tessera/app/gui.hpp"
#include "tessera/app/headless.hpp"
#include "tessera/app/panels.hpp"
#include "tessera/core/status.hpp"
#include "tessera/io/atomic_file.hpp"
#include "tessera/io/png.hpp"
#include "tessera/render/gl.hpp"
#include "tessera/render/window_context.hpp"

namespace tessera::app {

namespace fs = std::filesystem;

fs::path sample_session() {
  for (fs::path p : {fs::path(TESSERA_SOURCE_ROOT) / "data/samples/sample.json", fs::path("data/samples/sample.json")})
    if (fs::exists(p)) return p;
  return {};
}

namespace {

GuiState* g_gui = nullptr;  // GLFW callbacks carry no user data we can use besides the window pointer

void drop_callback(GLFWwindow* window, int count, const char** paths) {
  if (!g_gui) return;
  double x = 0, y = 0;
  glfwGetCursorPos(window, &x, &y);  // a trajectory dropped on a molecule's tree row attaches to it
  const auto row = molecule_row_at(*g_gui, glm::vec2(float(x), float(y)));
  for (int i = 0; i < count; ++i) {
    if (is_trajectory_file(paths[i])) g_gui->pending_attaches.push_back({paths[i], row});
    else g_gui->pending_opens.emplace_back(paths[i]);
  }
}

// Scripted runs: every Log line also goes to stderr, so scripts and CI see what the Log shows.
void echo_log(const Log& log, std::size_t& echoed) {
  const auto entries = log.entries();
  if (entries.size() < echoed) echoed = 0;  // the log was cleared or trimmed
  for (; echoed < entries.size(); ++echoed) {
    const auto& e = entries[echoed];
    std::fprintf(stderr, "tessera: %s%s\n", e.level == LogLevel::error ? "error: " : e.level == LogLevel::warning ? "warning: " : "",
                 e.text.c_str());
  }
}

// $TESSERA_GUI_ITEMS names a file that receives where the named widgets are (window pixels), so a
// script driving the window with real input events (xdotool) knows where to click.
void write_items(const GuiState& gui, const fs::path& file) {
  std::ostringstream o;
  for (const auto& [name, r] : gui.items) o << name << ' ' << r.x0 << ' ' << r.y0 << ' ' << r.x1 << ' ' << r.y1 << '\n';
  try { io::write_file_atomic(file, o.str()); } catch (const Error&) {}
}

int render_instead(const GuiOptions& o, const std::string& why) {
  fs::path session = !o.files.empty() && o.files.front().extension() == ".json" ? o.files.front() : sample_session();
  if (session.empty()) throw Error(StatusCode::unsupported, why + " and no session to render");
  fs::path out = o.screenshot.empty() ? fs::path("tessera-preview.png") : o.screenshot;
  std::fprintf(stderr, "tessera: %s; rendering %s to %s instead\n", why.c_str(), session.string().c_str(), out.string().c_str());
  HeadlessOptions ho;
  if (!o.backend.empty()) ho.backend = render::parse_backend(o.backend);
  io::write_png(out, render_session(session, ho));
  std::fprintf(stderr, "tessera: wrote %s\n", out.string().c_str());
  return 0;
}

}  // namespace

int run_gui(const GuiOptions& o) {
  if (!o.backend.empty() && o.backend != "window") return render_instead(o, "--gl " + o.backend + " has no window");
  if (!render::display_available()) return render_instead(o, "no display ($DISPLAY and $WAYLAND_DISPLAY are unset)");
  auto ctx = render::create_context({.backend = render::Backend::window, .width = 1600, .height = 1000, .title = "tessera"});
  auto* win = static_cast<render::WindowContext*>(ctx.get());
  if (const GLFWvidmode* mode = glfwGetVideoMode(glfwGetPrimaryMonitor()); mode && (mode->width < 1600 || mode->height < 1000))
    glfwSetWindowSize(win->window(), std::min(1600, mode->width), std::min(1000, mode->height));  // a small screen: fit it
  Workbench wb;
  GuiState gui;
  g_gui = &gui;
  glfwSetDropCallback(win->window(), drop_callback);
  wb.log.info(ctx->description());

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  // The layout and the browser's folder persist in the user's config dir; sessions hold the rest.
  const fs::path ini = settings_file();
  static std::string ini_name;
  ini_name = ini.string();
  std::error_code ec;
  if (!ini.empty()) fs::create_directories(ini.parent_path(), ec);
  ImGui::GetIO().IniFilename = ini.empty() || ec ? nullptr : ini_name.c_str();
  ImGui::GetIO().ConfigWindowsMoveFromTitleBarOnly = true;
  install_settings_handler(gui);
  apply_workbench_style();
  ImGui_ImplGlfw_InitForOpenGL(win->window(), true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  {
    render::Renderer renderer;
    render::Framebuffer fb(640, 480);
    // `tessera top.gro traj.xtc`: the structure first, then its trajectories (jobs run in order).
    for (const auto& f : o.files) open_async(wb, gui, f);
    if (o.files.empty())
      if (auto s = sample_session(); !s.empty()) open_async(wb, gui, s);
    if (o.max_frames > 0) wb.jobs.wait_all();  // scripted frames show (and log) what was asked for
    int frame = 0;
    std::size_t echoed = 0;
    const char* items_env = std::getenv("TESSERA_GUI_ITEMS");
    const fs::path items_file = items_env ? fs::path(items_env) : fs::path();
    while (!glfwWindowShouldClose(win->window()) && !gui.request_quit) {
      glfwPollEvents();
      wb.jobs.poll();
      for (auto& p : gui.pending_opens) open_async(wb, gui, p);
      gui.pending_opens.clear();
      for (auto& a : gui.pending_attaches) open_async(wb, gui, a.path, a.molecule);
      gui.pending_attaches.clear();
      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      handle_shortcuts(wb, gui);
      draw_panels(wb, gui);
      update_haptics(wb);
      update_pathlines(wb);
      // The GUI frame and `tessera render` share Workbench::render exactly.
      draw_viewport(wb, gui, [&](int w, int h) {
        fb.resize(w, h);
        wb.render(renderer, fb);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        return reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(fb.color_texture()));
      });
      ImGui::Render();
      int dw = 0, dh = 0;
      glfwGetFramebufferSize(win->window(), &dw, &dh);
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
      glViewport(0, 0, dw, dh);
      glClearColor(0.12f, 0.12f, 0.13f, 1);
      glClear(GL_COLOR_BUFFER_BIT);
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      ++frame;
      if (o.max_frames > 0) echo_log(wb.log, echoed);
      if (!items_file.empty() && frame % 5 == 0) write_items(gui, items_file);
      const bool last = o.max_frames > 0 && frame >= o.max_frames;
      if (gui.request_screenshot || (last && !o.screenshot.empty())) {
        // The whole window as the user sees it, panels included.
        Image img(dw, dh);
        glReadBuffer(GL_BACK);
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadPixels(0, 0, dw, dh, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
        Image flipped(dw, dh);
        for (int y = 0; y < dh; ++y) std::copy_n(img.pixel(0, dh - 1 - y), std::size_t(dw) * 4, flipped.pixel(0, y));
        fs::path out = !o.screenshot.empty() ? o.screenshot : fs::path("tessera-screenshot.png");
        try { io::write_png(out, flipped); wb.log.info("screenshot " + out.string()); } catch (const Error& e) { wb.log.error(e.what()); }
        gui.request_screenshot = false;
      }
      win->swap_buffers();
      if (last) break;
    }
    wb.jobs.cancel_all();
    wb.jobs.wait_all();
    if (o.max_frames > 0) echo_log(wb.log, echoed);
    wb.release_gpu();
  }
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  g_gui = nullptr;
  return 0;
}

}  // namespace tessera::app
