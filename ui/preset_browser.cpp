// The preset browser; see preset_browser.h.
#include "ui/preset_browser.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <set>

#include "renderer/core/text_util.h"
#include "ui/tf_editor.h"

namespace tfs::ui {

bool presetMatches(const BrowserItem& item, const PresetBrowserState& state) {
  if (!state.source.empty() && item.source != state.source) {
    return false;
  }
  const std::string haystack = detail::lower(item.entry->name + " " + item.source);
  for (const std::string& word : detail::splitWords(detail::lower(state.filter))) {
    if (haystack.find(word) == std::string::npos) {
      return false;
    }
  }
  return true;
}

void drawTfThumbnail(ImDrawList* dl, const ImVec2& min, const ImVec2& max,
                     const TransferFunction& tf) {
  auto [lo, hi] = pointSpan(tf);
  if (!(hi > lo)) {
    hi = lo + 1.0;
  }
  constexpr int kSteps = 48;
  const float w = (max.x - min.x) / kSteps;
  ImVec2 prev;
  for (int i = 0; i < kSteps; ++i) {
    const double x = lo + (hi - lo) * (i + 0.5) / kSteps;
    const glm::dvec3 c = tf.sampleColor(x);
    const ImU32 col = IM_COL32(static_cast<int>(c.r * 255.0), static_cast<int>(c.g * 255.0),
                               static_cast<int>(c.b * 255.0), 255);
    const float x0 = min.x + w * static_cast<float>(i);
    dl->AddRectFilled(ImVec2(x0, min.y), ImVec2(x0 + w + 0.5f, max.y), col);
  }
  for (int i = 0; i <= kSteps; ++i) {
    const double x = lo + (hi - lo) * i / kSteps;
    const float a = static_cast<float>(tf.sampleOpacity(x));
    const ImVec2 p(min.x + w * static_cast<float>(i), max.y - 1.0f - a * (max.y - min.y - 2.0f));
    if (i > 0) {
      dl->AddLine(prev, p, IM_COL32(0, 0, 0, 255), 3.0f);
      dl->AddLine(prev, p, IM_COL32(255, 255, 255, 255), 1.5f);
    }
    prev = p;
  }
  dl->AddRect(min, max, IM_COL32(90, 90, 90, 255));
}

int drawPresetBrowser(const std::vector<BrowserItem>& items, PresetBrowserState& state) {
  char filter[128];
  std::snprintf(filter, sizeof filter, "%s", state.filter.c_str());
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.55f);
  if (ImGui::InputTextWithHint("##filter", "filter by name", filter, sizeof filter)) {
    state.filter = filter;
  }
  tooltip("Words that must all appear in the preset's name or source");
  ImGui::SameLine();
  std::vector<std::string> sources;
  for (const auto& item : items) {
    if (std::find(sources.begin(), sources.end(), item.source) == sources.end()) {
      sources.push_back(item.source);
    }
  }
  ImGui::SetNextItemWidth(-1.0f);
  if (ImGui::BeginCombo("##source", state.source.empty() ? "every source" : state.source.c_str())) {
    if (ImGui::Selectable("every source", state.source.empty())) {
      state.source.clear();
    }
    for (const auto& s : sources) {
      if (ImGui::Selectable(s.c_str(), s == state.source)) {
        state.source = s;
      }
    }
    ImGui::EndCombo();
  }
  tooltip("Built-in presets, yours (the presets folder), or the maps of a file you loaded");
  int clicked = -1;
  int shown = 0;
  const float thumbW = 72.0f;
  const float rowH = ImGui::GetTextLineHeightWithSpacing() + 4.0f;
  ImGui::BeginChild("preset-list", ImVec2(0, 0), true);
  for (std::size_t i = 0; i < items.size(); ++i) {
    const BrowserItem& item = items[i];
    if (!presetMatches(item, state)) {
      continue;
    }
    ++shown;
    ImGui::PushID(static_cast<int>(i));
    const ImVec2 at = ImGui::GetCursorScreenPos();
    const std::string label = item.entry->name + (item.entry->colormapOnly ? "  (colour map)" : "");
    ImGui::SetCursorScreenPos(ImVec2(at.x + thumbW + 8.0f, at.y));
    if (ImGui::Selectable(label.c_str(), false, 0, ImVec2(0, rowH - 4.0f))) {
      clicked = static_cast<int>(i);
    }
    tooltip(item.entry->colormapOnly
                ? "Colour map: replaces only the colour curve, spread over the opacity's range"
                : item.source.c_str());
    drawTfThumbnail(ImGui::GetWindowDrawList(), ImVec2(at.x, at.y + 1.0f),
                    ImVec2(at.x + thumbW, at.y + rowH - 5.0f), item.entry->tf);
    ImGui::PopID();
  }
  if (shown == 0) {
    ImGui::TextDisabled("no preset matches");
  }
  ImGui::EndChild();
  return clicked;
}

}  // namespace tfs::ui
