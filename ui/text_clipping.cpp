// Clipped-text finder; see text_clipping.h.
#include "ui/text_clipping.h"

#include <imgui.h>
#include <imgui_internal.h>

#include <cmath>
#include <cstdio>
#include <cstring>

namespace tfs::ui {

namespace {
/// Items past a window's edge: its content (from the last frame's layout) wider than the room it
/// has, with no horizontal scroll bar; taller, where it has no vertical scroll bar either.
void findOverflow(std::vector<ClippedText>& out) {
  const ImGuiContext& g = *ImGui::GetCurrentContext();
  for (const ImGuiWindow* w : g.Windows) {
    if (!w->WasActive || w->Hidden || w->SkipItems || w->Collapsed) {
      continue;
    }
    const float roomX = w->ContentRegionRect.GetWidth();
    const float roomY = w->ContentRegionRect.GetHeight();
    char what[96];
    if (!w->ScrollbarX && w->ContentSize.x > roomX + 1.0f) {
      std::snprintf(what, sizeof what, "items run %.0f px past the right edge",
                    w->ContentSize.x - roomX);
      out.push_back({w->Name, w->ContentRegionRect.Max.x, w->ContentRegionRect.Min.y, what});
    }
    // The main menu bar is a window of its own whose content region ImGui leaves empty.
    const bool menuBar = std::strcmp(w->Name, "##MainMenuBar") == 0;
    const bool scrollsY =
        menuBar || w->ScrollbarY || (w->Flags & ImGuiWindowFlags_NoScrollbar) == 0;
    if (!scrollsY && w->ContentSize.y > roomY + 1.0f) {
      std::snprintf(what, sizeof what, "items run %.0f px past the bottom edge",
                    w->ContentSize.y - roomY);
      out.push_back({w->Name, w->ContentRegionRect.Min.x, w->ContentRegionRect.Max.y, what});
    }
  }
}

/// Glyphs (font-atlas quads other than the white pixel) with a corner outside their command's
/// clip rectangle: the GPU's scissor cuts them.
void findCutGlyphs(std::vector<ClippedText>& out) {
  const ImDrawData* data = ImGui::GetDrawData();
  if (data == nullptr) {
    return;
  }
  const ImGuiIO& io = ImGui::GetIO();
  const ImVec2 white = io.Fonts->TexUvWhitePixel;
  for (int l = 0; l < data->CmdListsCount; ++l) {
    const ImDrawList* list = data->CmdLists[l];
    // A line half out of a scrolling window's view is scrolled, not cut: only the sides count.
    const ImGuiWindow* owner =
        list->_OwnerName != nullptr ? ImGui::FindWindowByName(list->_OwnerName) : nullptr;
    const bool scrolls = owner != nullptr && owner->ScrollbarY;
    bool reported = false;
    for (const ImDrawCmd& cmd : list->CmdBuffer) {
      if (cmd.UserCallback != nullptr || cmd.TextureId != io.Fonts->TexID || reported) {
        continue;
      }
      const ImVec4 clip = cmd.ClipRect;
      for (unsigned int i = 0; i < cmd.ElemCount && !reported; ++i) {
        const ImDrawVert& v = list->VtxBuffer[static_cast<int>(
            cmd.VtxOffset + list->IdxBuffer[static_cast<int>(cmd.IdxOffset + i)])];
        const bool glyph = std::abs(v.uv.x - white.x) > 1e-6f || std::abs(v.uv.y - white.y) > 1e-6f;
        const bool cutX = v.pos.x < clip.x - 0.5f || v.pos.x > clip.z + 0.5f;
        const bool cutY = !scrolls && (v.pos.y < clip.y - 0.5f || v.pos.y > clip.w + 0.5f);
        if (glyph && (cutX || cutY)) {
          out.push_back({list->_OwnerName != nullptr ? list->_OwnerName : "?", v.pos.x, v.pos.y,
                         "a glyph cut at the clip rectangle"});
          reported = true;  // one report per window is enough to find it
        }
      }
    }
  }
}
/// Tabs that a full tab bar shrank below their label's width (ImGui then ends the label in an
/// ellipsis, which leaves no cut glyph to find).
void findShrunkTabs(std::vector<ClippedText>& out) {
  ImGuiContext& g = *ImGui::GetCurrentContext();
  for (int n = 0; n < g.TabBars.GetMapSize(); ++n) {
    const ImGuiTabBar* bar = g.TabBars.TryGetMapData(n);
    if (bar == nullptr || bar->CurrFrameVisible != g.FrameCount) {
      continue;
    }
    for (const ImGuiTabItem& tab : bar->Tabs) {
      if (tab.Width + 0.5f < tab.ContentWidth) {
        char what[160];
        std::snprintf(what, sizeof what, "the tab \"%s\" shrunk to %.0f of %.0f px",
                      bar->GetTabName(&tab), tab.Width, tab.ContentWidth);
        out.push_back({"tab bar", bar->BarRect.Min.x + tab.Offset, bar->BarRect.Min.y, what});
      }
    }
  }
}

}  // namespace

std::vector<ClippedText> findClippedText() {
  std::vector<ClippedText> out;
  findOverflow(out);
  findCutGlyphs(out);
  findShrunkTabs(out);
  return out;
}

}  // namespace tfs::ui
