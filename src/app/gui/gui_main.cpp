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

#include "tessera/app/gui.hpp"
#include "tessera/app/headless.hpp"
#include "tessera/app/panels.hpp"
#include "tessera/core/status.hpp"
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

// Viewport: renders the workbench into an offscreen framebuffer shown as an ImGui image, so the
// GUI frame and `tessera render` share Workbench::render exactly.
void draw_viewport(Workbench& wb, GuiState& gui, const render::Renderer& renderer, render::Framebuffer& fb) {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  const float top = ImGui::GetFrameHeight(), bottom = ImGui::GetFrameHeight() + 6 + 160;
  ImGui::SetNextWindowPos(ImVec2(vp->Pos.x + 320, vp->Pos.y + top), ImGuiCond_FirstUseEver);
  // The right column (380 px) is kept for the inspectors (Quality, Trajectory analysis).
  ImGui::SetNextWindowSize(ImVec2(vp->Size.x - 320 - 380, vp->Size.y - top - bottom), ImGuiCond_FirstUseEver);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  ImGui::Begin("Viewport", nullptr, ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse);
  ImVec2 size = ImGui::GetContentRegionAvail();
  int w = std::max(1, int(size.x)), h = std::max(1, int(size.y));
  fb.resize(w, h);
  wb.viewport_width = w;
  wb.viewport_height = h;
  wb.render(renderer, fb);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(fb.color_texture())), size, ImVec2(0, 1), ImVec2(1, 0));
  const ImVec2 lo = ImGui::GetItemRectMin();
  ImGuiIO& io = ImGui::GetIO();
  auto ndc = [&](ImVec2 m) { return glm::dvec2(2.0 * (m.x - lo.x) / w - 1.0, 1.0 - 2.0 * (m.y - lo.y) / h); };
  const double aspect = double(w) / double(h);
  const bool selecting = io.KeyCtrl || io.KeyAlt;
  if (ImGui::IsItemHovered() && selecting && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) gui.lasso = {ndc(io.MousePos)};
  if (!gui.lasso.empty()) {
    if (ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
      if (io.KeyAlt) gui.lasso.push_back(ndc(io.MousePos));
      else gui.lasso.resize(1), gui.lasso.push_back(ndc(io.MousePos));
      std::vector<ImVec2> pts;
      auto to_px = [&](glm::dvec2 p) { return ImVec2(lo.x + float((p.x + 1) * 0.5 * w), lo.y + float((1 - p.y) * 0.5 * h)); };
      if (io.KeyAlt) for (auto& p : gui.lasso) pts.push_back(to_px(p));
      else {
        auto a = gui.lasso.front(), b = gui.lasso.back();
        pts = {to_px(a), to_px({b.x, a.y}), to_px(b), to_px({a.x, b.y})};
      }
      ImGui::GetWindowDrawList()->AddPolyline(pts.data(), int(pts.size()), IM_COL32(0, 200, 255, 255), ImDrawFlags_Closed, 1.5f);
    } else {
      std::vector<glm::dvec2> poly = gui.lasso;
      if (poly.size() == 2) poly = {poly[0], {poly[1].x, poly[0].y}, poly[1], {poly[0].x, poly[1].y}};
      viewport_select(wb, gui, poly, aspect, io.KeyShift);
      gui.lasso.clear();
    }
  } else if (ImGui::IsItemHovered()) {
    if (ImGui::IsMouseReleased(ImGuiMouseButton_Left) && io.MouseDragMaxDistanceSqr[ImGuiMouseButton_Left] < 9.0f) {
      auto p = ndc(io.MousePos);
      viewport_pick(wb, gui, p.x, p.y, aspect);
    }
    double dx = io.MouseDelta.x / double(h), dy = io.MouseDelta.y / double(h);
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Left) && !io.KeyShift) wb.camera().orbit(dx, dy);
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Middle) || (ImGui::IsMouseDragging(ImGuiMouseButton_Left) && io.KeyShift))
      wb.camera().pan(dx, dy);
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Right)) wb.camera().zoom(std::exp(-dy * 2.0));
    if (io.MouseWheel != 0) wb.camera().zoom(std::pow(1.15, io.MouseWheel));
  }
  ImGui::End();
  ImGui::PopStyleVar();
}

void shortcuts(Workbench& wb, GuiState& gui) {
  ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput) return;
  bool ctrl = io.KeyCtrl;
  if (ctrl && ImGui::IsKeyPressed(GLFW_KEY_O)) gui.browser = {.open = true, .dir = gui.browser.dir};
  if (ctrl && ImGui::IsKeyPressed(GLFW_KEY_S)) {
    if (wb.session_path.empty()) gui.browser = {.open = true, .save_mode = true, .dir = gui.browser.dir, .filename = "session.json"};
    else try { wb.save_session(wb.session_path); } catch (const Error& e) { wb.log.error(e.what()); }
  }
  if (ctrl && ImGui::IsKeyPressed(GLFW_KEY_Z)) wb.undo.undo();
  if (ctrl && ImGui::IsKeyPressed(GLFW_KEY_Y)) wb.undo.redo();
  if (ctrl && ImGui::IsKeyPressed(GLFW_KEY_Q)) gui.request_quit = true;
  if (!ctrl && ImGui::IsKeyPressed(GLFW_KEY_F)) wb.fit_view();
  if (!ctrl && ImGui::IsKeyPressed(GLFW_KEY_O)) {
    wb.camera().projection = wb.camera().projection == Projection::orthographic ? Projection::perspective : Projection::orthographic;
  }
  if (ImGui::IsKeyPressed(GLFW_KEY_F12)) gui.request_screenshot = true;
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
  Workbench wb;
  GuiState gui;
  g_gui = &gui;
  glfwSetDropCallback(win->window(), drop_callback);
  wb.log.info(ctx->description());

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // layout is deterministic; sessions hold what matters
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(win->window(), true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  {
    render::Renderer renderer;
    render::Framebuffer fb(640, 480);
    if (o.max_frames > 0) {  // scripted runs: the log goes to stderr too
      wb.log.echo_to_stderr = true;
      wb.log.echo_from = LogLevel::info;
    }
    // `tessera top.gro traj.xtc`: the structure first, then its trajectories (jobs run in order).
    for (const auto& f : o.files) open_async(wb, gui, f);
    if (o.files.empty())
      if (auto s = sample_session(); !s.empty()) open_async(wb, gui, s);
    if (o.max_frames > 0) wb.jobs.wait_all();  // scripted frames show what was asked for
    int frame = 0;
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
      shortcuts(wb, gui);
      draw_panels(wb, gui);
      draw_viewport(wb, gui, renderer, fb);
      ImGui::Render();
      int dw = 0, dh = 0;
      glfwGetFramebufferSize(win->window(), &dw, &dh);
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
      glViewport(0, 0, dw, dh);
      glClearColor(0.12f, 0.12f, 0.13f, 1);
      glClear(GL_COLOR_BUFFER_BIT);
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      ++frame;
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
    wb.release_gpu();
  }
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  g_gui = nullptr;
  return 0;
}

}  // namespace tessera::app
