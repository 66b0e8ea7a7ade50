#pragma once
// Reads back the text ImGui drew in the last frame, from the draw lists alone: every glyph quad
// carries its glyph's atlas coordinates, so the vertex buffer spells out what each window showed.
// Lets panel tests on the null backend assert what a panel displayed, not what the model holds.
#include <imgui.h>

#include <algorithm>
#include <map>
#include <string>
#include <utility>

namespace tessera::test {

/// Text of the draw lists whose owner window name starts with `window` ("" = all), spaces removed
/// (ImGui draws no quad for a space), one '\n' per text line.
inline std::string drawn_text(const std::string& window = "") {
  const ImFont* font = ImGui::GetIO().Fonts->Fonts[0];
  std::map<std::pair<float, float>, const ImFontGlyph*> by_uv;
  for (const ImFontGlyph& g : font->Glyphs)
    if (g.Visible) by_uv.emplace(std::make_pair(g.U0, g.V0), &g);
  std::string out;
  const ImDrawData* dd = ImGui::GetDrawData();
  for (int l = 0; dd && l < dd->CmdListsCount; ++l) {
    const ImDrawList* list = dd->CmdLists[l];
    const std::string owner = list->_OwnerName ? list->_OwnerName : "";
    if (owner.rfind(window, 0) != 0) continue;
    float line_y = -1e9f;
    const auto& v = list->VtxBuffer;
    for (int i = 0; i + 3 < v.Size;) {
      const auto it = by_uv.find({v[i].uv.x, v[i].uv.y});
      if (it == by_uv.end() || v[i + 2].uv.x != it->second->U1 || v[i + 2].uv.y != it->second->V1) {
        ++i;
        continue;
      }
      if (std::abs(v[i].pos.y - it->second->Y0 - line_y) > 0.5f) {
        out += '\n';
        line_y = v[i].pos.y - it->second->Y0;
      }
      out += char(it->second->Codepoint < 128 ? it->second->Codepoint : '?');
      i += 4;
    }
    out += '\n';
  }
  return out;
}

/// `needle` appears in `text`, spaces and line breaks ignored (wrapped text breaks anywhere).
inline bool shows(std::string text, std::string needle) {
  text.erase(std::remove(text.begin(), text.end(), '\n'), text.end());
  needle.erase(std::remove(needle.begin(), needle.end(), ' '), needle.end());
  return text.find(needle) != std::string::npos;
}

}  // namespace tessera::test
