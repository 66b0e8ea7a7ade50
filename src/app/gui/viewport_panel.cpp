// The Viewport window: the 3D view as an ImGui image, and the mouse over it. An invisible button
// covers the image, so a press there makes the view the active item: ImGui then never starts a
// window move from it, and the drag is the camera's or the selection's.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "tessera/app/layers/haptics_layer.hpp"
#include "tessera/app/layers/holes_layer.hpp"
#include "tessera/app/mesh_document.hpp"
#include "tessera/app/molecule_document.hpp"
#include "tessera/app/panels.hpp"

namespace tessera::app {

namespace {

using Drag = GuiState::ViewDrag;

constexpr ImU32 kOutline = IM_COL32(0, 160, 255, 255);
constexpr ImU32 kOutlineFill = IM_COL32(0, 160, 255, 40);

struct ViewMap {
  ImVec2 lo;
  int w = 1, h = 1;
  glm::dvec2 ndc(ImVec2 m) const { return {2.0 * (m.x - lo.x) / w - 1.0, 1.0 - 2.0 * (m.y - lo.y) / h}; }
  ImVec2 px(glm::dvec2 p) const { return ImVec2(lo.x + float((p.x + 1) * 0.5 * w), lo.y + float((1 - p.y) * 0.5 * h)); }
  double aspect() const { return double(w) / double(h); }
};

std::vector<glm::dvec2> box_polygon(glm::dvec2 a, glm::dvec2 b) { return {a, {b.x, a.y}, b, {a.x, b.y}}; }

void note_rect(GuiState& gui, const std::string& name, ImVec2 a, ImVec2 b) {
  gui.items[name] = {std::min(a.x, b.x), std::min(a.y, b.y), std::max(a.x, b.x), std::max(a.y, b.y)};
}

// The mouse on the view. Modifiers are read at the press: releasing Ctrl before the button still
// finishes the box. Shift held at the release adds to the selection.
void handle_mouse(Workbench& wb, GuiState& gui, const ViewMap& map, bool wheel_is_taken) {
  ImGuiIO& io = ImGui::GetIO();
  if (ImGui::IsItemActivated()) {
    gui.drag_distance_px = 0;
    if (ImGui::IsMouseClicked(ImGuiMouseButton_Right)) gui.drag = Drag::zoom;
    else if (ImGui::IsMouseClicked(ImGuiMouseButton_Middle)) gui.drag = Drag::pan;
    else if (io.KeyCtrl) gui.drag = Drag::box;
    else if (io.KeyAlt) gui.drag = Drag::lasso;
    else if (io.KeyShift) gui.drag = Drag::pan;
    else gui.drag = Drag::orbit;
    gui.lasso.clear();
    if (gui.drag == Drag::box || gui.drag == Drag::lasso) gui.lasso = {map.ndc(io.MousePos)};
  }
  if (ImGui::IsItemActive() && gui.drag != Drag::none) {
    gui.drag_distance_px += std::hypot(io.MouseDelta.x, io.MouseDelta.y);
    const double dx = io.MouseDelta.x / double(map.h), dy = io.MouseDelta.y / double(map.h);
    switch (gui.drag) {
      case Drag::orbit: if (dx != 0 || dy != 0) wb.camera().orbit(dx, dy); break;
      case Drag::pan: if (dx != 0 || dy != 0) wb.camera().pan(dx, dy); break;
      case Drag::zoom: if (dy != 0) wb.camera().zoom(std::exp(-dy * 2.0)); break;
      case Drag::box: gui.lasso.resize(1); gui.lasso.push_back(map.ndc(io.MousePos)); break;
      case Drag::lasso: {
        const ImVec2 last = map.px(gui.lasso.back());
        if (std::hypot(io.MousePos.x - last.x, io.MousePos.y - last.y) >= 2.0f) gui.lasso.push_back(map.ndc(io.MousePos));
        break;
      }
      case Drag::none: break;
    }
  }
  if (ImGui::IsItemDeactivated()) {
    const bool click = gui.drag_distance_px < 3.0f;
    if (gui.drag == Drag::box && gui.lasso.size() == 2 && !click)
      viewport_select(wb, gui, box_polygon(gui.lasso[0], gui.lasso[1]), map.aspect(), io.KeyShift);
    else if (gui.drag == Drag::lasso && gui.lasso.size() >= 3)
      viewport_select(wb, gui, gui.lasso, map.aspect(), io.KeyShift);
    else if (gui.drag == Drag::orbit && click) {
      const auto p = map.ndc(io.MousePos);
      viewport_pick(wb, gui, p.x, p.y, map.aspect());
    }
    gui.drag = Drag::none;
    gui.lasso.clear();
  }
  if (ImGui::IsItemHovered() && io.MouseWheel != 0 && !wheel_is_taken) wb.camera().zoom(std::pow(1.15, io.MouseWheel));
}

// The virtual haptic device driven by the mouse (docs/haptics.md): the hand follows the mouse in
// the plane through the stylus facing the view, the wheel moves it in depth, G held is its button.
HapticsLayer* mouse_driven_stylus(Workbench& wb) {
  auto* doc = wb.active_document_as<MoleculeDocument>();
  if (!doc) return nullptr;
  for (auto* h : doc->layers().all_of<HapticsLayer>())
    if (h->running() && h->virtual_device() && h->representation().mouse_drives_stylus) return h;
  return nullptr;
}

void drive_stylus(Workbench& wb, HapticsLayer& h, const ViewMap& map) {
  ImGuiIO& io = ImGui::GetIO();
  h.set_button(ImGui::IsKeyDown(GLFW_KEY_G) && !io.WantTextInput);  // ImGui 1.86 indexes keys by GLFW code
  if (!ImGui::IsItemHovered() || ImGui::IsItemActive()) return;  // a drag is the camera's
  const glm::dvec2 p = map.ndc(io.MousePos);
  glm::dvec3 o, d, co, view;
  wb.camera().ray(p.x, p.y, map.aspect(), o, d);
  wb.camera().ray(0.0, 0.0, map.aspect(), co, view);
  glm::dvec3 stylus = h.stylus();
  // Depth: a wheel notch moves the hand a twentieth of the view distance.
  if (io.MouseWheel != 0) stylus += view * (-double(io.MouseWheel) * 0.05 * wb.camera().distance);
  const double denom = glm::dot(d, view);
  if (std::abs(denom) < 1e-9) return;
  const double t = glm::dot(stylus - o, view) / denom;
  if (t > 0.0) h.set_stylus(o + t * d);
}

// The box or lasso as it is being drawn.
void draw_selection_shape(const GuiState& gui, const ViewMap& map, ImDrawList* dl) {
  if (gui.lasso.size() < 2) return;
  if (gui.drag == Drag::box) {
    const ImVec2 a = map.px(gui.lasso[0]), b = map.px(gui.lasso[1]);
    const ImVec2 mn(std::min(a.x, b.x), std::min(a.y, b.y)), mx(std::max(a.x, b.x), std::max(a.y, b.y));
    dl->AddRectFilled(mn, mx, kOutlineFill);
    dl->AddRect(mn, mx, kOutline, 0, 0, 1.5f);
  } else if (gui.drag == Drag::lasso) {
    std::vector<ImVec2> pts;
    for (const auto& p : gui.lasso) pts.push_back(map.px(p));
    dl->AddPolyline(pts.data(), int(pts.size()), kOutline, ImDrawFlags_Closed, 1.5f);
  }
}

// The picked element outlined and its nearest node ringed, drawn over the image so they stay
// visible whatever the element's colour.
void draw_pick(Workbench& wb, GuiState& gui, const ViewMap& map, ImDrawList* dl) {
  if (!gui.pick || wb.active_kind() != WorkspaceKind::fe) return;
  auto& docs = wb.workspace(WorkspaceKind::fe).documents;
  auto* d = gui.pick->document < docs.size() ? dynamic_cast<MeshDocument*>(docs[gui.pick->document].get()) : nullptr;
  if (!d || !d->visible) return;
  const auto& m = d->model();
  if (gui.pick->shell < 0 || std::size_t(gui.pick->shell) >= m.shell_count()) return;
  const glm::dmat4 vp = wb.camera().proj(map.aspect()) * wb.camera().view();
  auto project = [&](const glm::dvec3& w, ImVec2& out) {
    const glm::dvec4 c = vp * glm::dvec4(w, 1.0);
    if (c.w <= 0) return false;
    out = map.px(glm::dvec2(c) / c.w);
    return true;
  };
  const auto s = std::size_t(gui.pick->shell);
  const auto corners = m.shell_corners(s);
  std::vector<ImVec2> pts;
  for (int k = 0; k < m.shell_corner_count(s); ++k) {
    ImVec2 p;
    if (!project(m.node_position(std::size_t(corners[k])), p)) return;
    pts.push_back(p);
  }
  dl->AddPolyline(pts.data(), int(pts.size()), IM_COL32(20, 20, 20, 255), ImDrawFlags_Closed, 5.0f);
  dl->AddPolyline(pts.data(), int(pts.size()), IM_COL32(255, 190, 0, 255), ImDrawFlags_Closed, 2.5f);
  ImVec2 mn = pts[0], mx = pts[0];
  for (auto p : pts) mn = ImVec2(std::min(mn.x, p.x), std::min(mn.y, p.y)), mx = ImVec2(std::max(mx.x, p.x), std::max(mx.y, p.y));
  note_rect(gui, "viewport.pick", mn, mx);
  if (gui.pick->node >= 0 && std::size_t(gui.pick->node) < m.node_count()) {
    ImVec2 p;
    if (project(m.node_position(std::size_t(gui.pick->node)), p)) {
      dl->AddCircleFilled(p, 5.0f, IM_COL32(255, 60, 200, 255));
      dl->AddCircle(p, 6.0f, IM_COL32(20, 20, 20, 255), 0, 1.5f);
      note_rect(gui, "viewport.pick_node", ImVec2(p.x - 6, p.y - 6), ImVec2(p.x + 6, p.y + 6));
    }
  }
}

// Where the nodes of the loop highlighted in the Holes list are on screen, for the scripted
// window runs that box-select two of them (a split); the holes layer draws them.
void note_loop_nodes(Workbench& wb, GuiState& gui, const ViewMap& map) {
  if (wb.active_kind() != WorkspaceKind::fe) return;
  for (auto& doc : wb.workspace(WorkspaceKind::fe).documents) {
    auto* d = dynamic_cast<MeshDocument*>(doc.get());
    auto* layer = d && d->visible ? d->layers().find_as<HolesLayer>() : nullptr;
    if (!layer || !layer->visible() || layer->highlight() < 0) continue;
    const fe::HoleResult& r = layer->require_holes();
    if (std::size_t(layer->highlight()) >= r.loops.size()) continue;
    const glm::dmat4 vp = wb.camera().proj(map.aspect()) * wb.camera().view();
    const auto& nodes = r.loops[std::size_t(layer->highlight())].nodes;
    for (std::size_t k = 0; k < nodes.size() && k < 64; ++k) {
      const glm::dvec4 c = vp * glm::dvec4(d->model().node_position(std::size_t(nodes[k])), 1.0);
      if (c.w <= 0) continue;
      const ImVec2 p = map.px(glm::dvec2(c) / c.w);
      note_rect(gui, "viewport.loop_node." + std::to_string(k), ImVec2(p.x - 1, p.y - 1), ImVec2(p.x + 1, p.y + 1));
    }
    return;
  }
}

void draw_hint(const ViewMap& map, ImDrawList* dl) {
  const char* hint = "drag: orbit   Shift/middle: pan   right/wheel: zoom   click: pick   Ctrl+drag: box   Alt+drag: lasso";
  const ImVec2 ts = ImGui::CalcTextSize(hint);
  if (ts.x + 12 > float(map.w)) hint = "drag orbit, Shift pan, wheel zoom, Ctrl box, Alt lasso";
  const ImVec2 p(map.lo.x + 6, map.lo.y + float(map.h) - ImGui::GetFontSize() - 6);
  const ImVec2 s = ImGui::CalcTextSize(hint);
  dl->AddRectFilled(ImVec2(p.x - 3, p.y - 1), ImVec2(p.x + s.x + 3, p.y + s.y + 1), IM_COL32(255, 255, 255, 200), 3);
  dl->AddText(p, IM_COL32(40, 40, 48, 255), hint);
}

}  // namespace

void draw_viewport(Workbench& wb, GuiState& gui, const std::function<ImTextureID(int, int)>& render) {
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  begin_tiled(gui, "Viewport", gui.tiles.viewport, nullptr,
              ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse);
  ImGui::PopStyleVar();
  const ImVec2 size = ImGui::GetContentRegionAvail();
  ViewMap map{ImGui::GetCursorScreenPos(), std::max(1, int(size.x)), std::max(1, int(size.y))};
  wb.viewport_width = map.w;
  wb.viewport_height = map.h;
  const ImVec2 hi(map.lo.x + float(map.w), map.lo.y + float(map.h));
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddImage(render(map.w, map.h), map.lo, hi, ImVec2(0, 1), ImVec2(1, 0));
  ImGui::InvisibleButton("##view", ImVec2(float(map.w), float(map.h)),
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight | ImGuiButtonFlags_MouseButtonMiddle);
  note_item(gui, "viewport");
  HapticsLayer* stylus = mouse_driven_stylus(wb);
  handle_mouse(wb, gui, map, stylus != nullptr);
  if (stylus) drive_stylus(wb, *stylus, map);
  dl->PushClipRect(map.lo, hi, true);
  draw_pick(wb, gui, map, dl);
  note_loop_nodes(wb, gui, map);
  draw_selection_shape(gui, map, dl);
  draw_hint(map, dl);
  dl->PopClipRect();
  ImGui::End();
}

}  // namespace tessera::app
