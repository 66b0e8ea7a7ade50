// The before -> after tables every repair section shows: elements beyond a hard limit per
// criterion, and per part for the parts the run changed (an engineer repairs part by part).
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "repair_sections.hpp"

namespace tessera::app {

namespace {

void setup_columns(const char* first) {
  ImGui::TableSetupColumn(first, ImGuiTableColumnFlags_WidthStretch, 3.0f);
  ImGui::TableSetupColumn("before", ImGuiTableColumnFlags_WidthFixed, ImGui::CalcTextSize("before").x);
  ImGui::TableSetupColumn("after", ImGuiTableColumnFlags_WidthFixed, ImGui::CalcTextSize("before").x);
  ImGui::TableHeadersRow();
}

void row(const char* label, int before, int after) {
  ImGui::TableNextRow();
  ImGui::TableNextColumn();
  ImGui::TextWrapped("%s", label);
  ImGui::TableNextColumn();
  ImGui::Text("%d", before);
  ImGui::TableNextColumn();
  ImGui::Text("%d", after);
}

bool part_changed(const fe::PartQuality& b, const fe::PartQuality& a) {
  if (b.hard_failing_element_count != a.hard_failing_element_count) return true;
  for (int k = 0; k < fe::metric_count; ++k)
    if (b.criteria[std::size_t(k)].worst != a.criteria[std::size_t(k)].worst && !std::isnan(b.criteria[std::size_t(k)].worst)) return true;
  return false;
}

}  // namespace

void draw_failing_tables(const char* id, const fe::QualityReport& before, const fe::QualityReport& after) {
  ImGui::PushID(id);
  if (ImGui::BeginTable("quality", 3, ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) {
    setup_columns("criterion (failing elements)");
    for (int k = 0; k < fe::metric_count; ++k)
      row(fe::metric_name(fe::Metric(k)), before.criteria[std::size_t(k)].hard_failing_count, after.criteria[std::size_t(k)].hard_failing_count);
    ImGui::EndTable();
  }
  std::vector<std::size_t> parts;
  for (std::size_t p = 0; p < before.parts.size() && p < after.parts.size(); ++p)
    if (part_changed(before.parts[p], after.parts[p])) parts.push_back(p);
  if (!parts.empty() && ImGui::TreeNode("parts", "Per part (%zu changed)", parts.size())) {
    const float height = std::min(float(parts.size() + 1), 10.0f) * ImGui::GetTextLineHeightWithSpacing() + 4;
    if (ImGui::BeginTable("parts", 3, ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp | ImGuiTableFlags_ScrollY,
                          ImVec2(0, height))) {
      ImGui::TableSetupScrollFreeze(0, 1);
      setup_columns("part (failing elements)");
      ImGuiListClipper clip;
      clip.Begin(int(parts.size()));
      while (clip.Step())
        for (int i = clip.DisplayStart; i < clip.DisplayEnd; ++i) {
          const fe::PartQuality &b = before.parts[parts[std::size_t(i)]], &a = after.parts[parts[std::size_t(i)]];
          const std::string label = std::to_string(b.part_id) + " " + b.name;
          row(label.c_str(), b.hard_failing_element_count, a.hard_failing_element_count);
        }
      ImGui::EndTable();
    }
    ImGui::TreePop();
  }
  ImGui::PopID();
}

}  // namespace tessera::app
