// The UI's font; see ui_font.h.
#include "ui/ui_font.h"

#include <imgui.h>

#include <cstdlib>
#include <filesystem>

namespace tfs::ui {

std::string uiFontPath() {
  if (const char* f = std::getenv("TFS_FONT"); f != nullptr && *f != '\0') {
    return f;
  }
  for (const char* p : {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
                        "/usr/share/fonts/dejavu/DejaVuSans.ttf"}) {
    std::error_code ec;
    if (std::filesystem::exists(p, ec)) {
      return p;
    }
  }
  return {};
}

std::string loadUiFont(ImGuiIO& io, float pixels) {
  std::string path = uiFontPath();
  std::error_code ec;
  if (path.empty() || !std::filesystem::exists(path, ec)) {
    return {};
  }
  // The ranges must outlive the atlas build: kept for the process.
  static ImVector<ImWchar> ranges;
  if (ranges.empty()) {
    ImFontGlyphRangesBuilder builder;
    builder.AddRanges(io.Fonts->GetGlyphRangesDefault());  // Basic Latin, Latin-1
    static const ImWchar kExtra[] = {
        0x0100, 0x017F,  // Latin Extended-A (Ĉ)
        0x0370, 0x03FF,  // Greek (α, Δ)
        0x2010, 0x205E,  // dashes, quotes, bullets, ellipsis
        0x2070, 0x209F,  // super- and subscripts
        0x2190, 0x21FF,  // arrows
        0x2200, 0x22FF,  // mathematical operators (≈, ≤, ∇, ×)
        0x25A0, 0x25FF,  // geometric shapes (▲ ▼ ◆)
        0,
    };
    builder.AddRanges(kExtra);
    builder.BuildRanges(&ranges);
  }
  ImFontConfig config;
  config.OversampleH = 2;
  ImFont* font = io.Fonts->AddFontFromFileTTF(path.c_str(), pixels, &config, ranges.Data);
  if (font == nullptr) {
    return {};
  }
  io.FontDefault = font;
  return path;
}

}  // namespace tfs::ui
