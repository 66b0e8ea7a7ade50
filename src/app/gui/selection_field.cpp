// Text fields applied on Enter that keep a refused text, mark the column it went wrong at and say
// why right under the field (the Log alone is out of sight).
#include <imgui.h>

#include <cstdio>

#include "tessera/app/panels.hpp"
#include "tessera/core/status.hpp"

namespace tessera::app {

namespace {

// "selection:1:13: expected ..." reads better under the field as "column 13: expected ...".
std::string short_message(const std::string& what, int column) {
  std::size_t p = 0;
  for (int colons = 0; colons < 3 && p != std::string::npos; ++colons) p = what.find(':', p == 0 ? 0 : p + 1);
  if (column > 0 && p != std::string::npos && p + 1 < what.size())
    return "column " + std::to_string(column) + ":" + what.substr(p + 1);
  return what;
}

}  // namespace

bool validated_input(GuiState& gui, const std::string& key, const char* label, const std::string& value,
                     const std::function<void(const std::string&)>& apply) {
  auto& f = gui.fields[key];
  if (!f.editing && f.error.empty()) f.text = value;
  char buf[512];
  std::snprintf(buf, sizeof buf, "%s", f.text.c_str());
  const bool bad = !f.error.empty();
  if (bad) ImGui::PushStyleColor(ImGuiCol_FrameBg, IM_COL32(110, 30, 30, 255));
  const bool enter = ImGui::InputText(label, buf, sizeof buf, ImGuiInputTextFlags_EnterReturnsTrue);
  if (bad) ImGui::PopStyleColor();
  note_item(gui, key);
  const ImVec2 frame_min = ImGui::GetItemRectMin(), item_max = ImGui::GetItemRectMax();
  if (ImGui::IsItemActive() || enter) {
    if (f.text != buf) f.editing = true;
    f.text = buf;
  }
  bool applied = false;
  if (enter) {
    try {
      apply(f.text);
      f.error.clear();
      f.error_column = 0;
      f.editing = false;
      applied = true;
    } catch (const ParseError& e) {
      f.error_column = e.where().column;
      f.error = short_message(e.what(), f.error_column);
    } catch (const Error& e) {
      f.error_column = 0;
      f.error = e.what();
    }
  }
  if (!f.error.empty()) {
    if (f.error_column > 0) {
      // Under the character the parser stopped at (or just past the end).
      const std::size_t c = std::min(std::size_t(f.error_column - 1), f.text.size());
      const float pad = ImGui::GetStyle().FramePadding.x;
      const float x0 = frame_min.x + pad + ImGui::CalcTextSize(f.text.substr(0, c).c_str()).x;
      const float cw = ImGui::CalcTextSize(c < f.text.size() ? f.text.substr(c, 1).c_str() : " ").x;
      const float y = frame_min.y + ImGui::GetFrameHeight() - 3;
      ImGui::GetWindowDrawList()->AddRectFilled(ImVec2(x0, y), ImVec2(x0 + std::max(cw, 6.0f), y + 2.5f), IM_COL32(255, 80, 70, 255));
      gui.items[key + ".mark"] = {x0, y, x0 + std::max(cw, 6.0f), y + 2.5f};
    }
    ImGui::PushStyleColor(ImGuiCol_Text, IM_COL32(255, 110, 100, 255));
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextUnformatted(f.error.c_str());
    ImGui::PopTextWrapPos();
    ImGui::PopStyleColor();
    note_item(gui, key + ".error");
  }
  (void)item_max;
  return applied;
}

}  // namespace tessera::app
