// The preset browser; see preset_browser.h.
#include "ui/preset_browser.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <set>

#include "renderer/core/text_util.h"
#include "ui/draw_util.h"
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

std::vector<NoteGroup> groupNotes(const std::vector<std::string>& notes) {
  std::vector<NoteGroup> out;
  for (const std::string& note : notes) {
    const std::size_t colon = note.find(": ");
    const std::string name = colon == std::string::npos ? std::string() : note.substr(0, colon);
    const std::string what = colon == std::string::npos ? note : note.substr(colon + 2);
    auto it =
        std::find_if(out.begin(), out.end(), [&](const NoteGroup& g) { return g.what == what; });
    if (it == out.end()) {
      out.push_back({what, {}});
      it = out.end() - 1;
    }
    if (!name.empty()) {
      it->names.push_back(name);
    }
  }
  return out;
}

std::string browserLabel(const std::vector<BrowserItem>& items, std::size_t index) {
  const BrowserItem& item = items[index];
  std::string label = item.entry->name + (item.entry->colormapOnly ? "  (colour map)" : "");
  const std::string name = detail::lower(item.entry->name);
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i != index && detail::lower(items[i].entry->name) == name) {
      const std::string file = item.entry->path.empty()
                                   ? std::string()
                                   : std::filesystem::path(item.entry->path).filename().string();
      label += "  (" + item.source +
               (file.empty() || file == item.source ? std::string() : ": " + file) + ")";
      break;
    }
  }
  return label;
}

void drawTfThumbnail(ImDrawList* dl, const ImVec2& min, const ImVec2& max,
                     const TransferFunction& tf) {
  const std::pair<double, double> span = pointSpan(tf);
  const double lo = span.first;
  const double hi = span.second > span.first ? span.second : span.first + 1.0;
  const auto toScreen = [&](double x) {
    return min.x + static_cast<float>((x - lo) / (hi - lo)) * (max.x - min.x);
  };
  const auto toTf = [&](float x) { return lo + (hi - lo) * (x - min.x) / (max.x - min.x); };
  // Both curves are piecewise linear in x: drawn through their own points, exactly.
  std::vector<float> at;
  for (const auto& p : tf.color) {
    at.push_back(toScreen(p.x));
  }
  addGradient(dl, min, max, breakpoints(min.x, max.x, at), [&](float x) {
    const glm::dvec3 c = tf.sampleColor(toTf(x));
    return IM_COL32(static_cast<int>(c.r * 255.0), static_cast<int>(c.g * 255.0),
                    static_cast<int>(c.b * 255.0), 255);
  });
  std::vector<float> xs;
  if (tf.gaussians.empty()) {
    at.clear();
    for (const auto& p : tf.opacity) {
      at.push_back(toScreen(p.x));
    }
    xs = breakpoints(min.x, max.x, at);
  } else {  // Gaussians are curved: sampled
    constexpr int kSteps = 48;
    for (int i = 0; i <= kSteps; ++i) {
      xs.push_back(min.x + (max.x - min.x) * static_cast<float>(i) / kSteps);
    }
  }
  std::vector<ImVec2> curve;
  for (float x : xs) {
    const auto a = static_cast<float>(tf.sampleOpacity(toTf(x)));
    curve.emplace_back(x, max.y - 1.0f - a * (max.y - min.y - 2.0f));
  }
  const int n = static_cast<int>(curve.size());
  dl->AddPolyline(curve.data(), n, IM_COL32(0, 0, 0, 255), ImDrawFlags_None, 3.0f);
  dl->AddPolyline(curve.data(), n, IM_COL32(255, 255, 255, 255), ImDrawFlags_None, 1.5f);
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
    const std::string label = browserLabel(items, i);
    ImGui::SetCursorScreenPos(ImVec2(at.x + thumbW + 8.0f, at.y));
    if (ImGui::Selectable(label.c_str(), false, 0, ImVec2(0, rowH - 4.0f))) {
      clicked = static_cast<int>(i);
    }
    tooltip(item.entry->colormapOnly
                ? "Colour map: replaces only the colour curve, spread over the data's value range"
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
