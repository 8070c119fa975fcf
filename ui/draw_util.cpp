// Drawing helpers; see draw_util.h.
#include "ui/draw_util.h"

#include <algorithm>

namespace tfs::ui {

std::vector<float> breakpoints(float x0, float x1, const std::vector<float>& at) {
  std::vector<float> xs{x0};
  for (float x : at) {
    if (x > x0 && x < x1) {
      xs.push_back(x);
    }
  }
  std::sort(xs.begin(), xs.end());
  // More pieces than pixel columns (a colour map of many stops on a small thumbnail): one per
  // column instead, as a per-pixel sampling would draw it.
  if (static_cast<float>(xs.size()) > x1 - x0 + 1.0f) {
    xs.clear();
    for (float x = x0; x < x1; x += 1.0f) {
      xs.push_back(x);
    }
  }
  if (x1 > x0) {
    xs.push_back(x1);
  }
  return xs;
}

void addGradient(ImDrawList* dl, ImVec2 min, ImVec2 max, const std::vector<float>& xs,
                 const std::function<ImU32(float)>& colourAt) {
  for (std::size_t i = 1; i < xs.size(); ++i) {
    const ImU32 a = colourAt(xs[i - 1]);
    const ImU32 b = colourAt(xs[i]);
    dl->AddRectFilledMultiColor(ImVec2(xs[i - 1], min.y), ImVec2(xs[i], max.y), a, b, b, a);
  }
}

void addFilledUnder(ImDrawList* dl, const std::vector<ImVec2>& points,
                    const std::vector<ImU32>& colours, float bottom) {
  if (points.size() < 2 || colours.size() != points.size()) {
    return;
  }
  const ImVec2 uv = ImGui::GetFontTexUvWhitePixel();
  const auto segments = static_cast<int>(points.size() - 1);
  dl->PrimReserve(segments * 6, segments * 4);
  for (std::size_t i = 1; i < points.size(); ++i) {
    const auto base = static_cast<ImDrawIdx>(dl->_VtxCurrentIdx);
    dl->PrimWriteVtx(ImVec2(points[i - 1].x, bottom), uv, colours[i - 1]);
    dl->PrimWriteVtx(points[i - 1], uv, colours[i - 1]);
    dl->PrimWriteVtx(points[i], uv, colours[i]);
    dl->PrimWriteVtx(ImVec2(points[i].x, bottom), uv, colours[i]);
    for (int k : {0, 1, 2, 0, 2, 3}) {
      dl->PrimWriteIdx(static_cast<ImDrawIdx>(base + k));
    }
  }
}

std::string fitText(const std::string& text, float width) {
  if (ImGui::CalcTextSize(text.c_str()).x <= width) {
    return text;
  }
  std::size_t n = text.size();
  while (n > 0) {
    --n;
    while (n > 0 && (static_cast<unsigned char>(text[n]) & 0xC0u) == 0x80u) {
      --n;  // a continuation byte: back to the sequence's start
    }
    std::string cut = text.substr(0, n) + "...";
    if (ImGui::CalcTextSize(cut.c_str()).x <= width) {
      return cut;
    }
  }
  return ImGui::CalcTextSize("...").x <= width ? "..." : "";
}

}  // namespace tfs::ui
