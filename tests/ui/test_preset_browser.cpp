// The preset browser: filtering by words of the name or source and by source, and a click on a
// row picks that preset.
#include <gtest/gtest.h>
#include <imgui.h>

#include "imgui_test_support.h"
#include "ui/preset_browser.h"

namespace tfs::ui {
namespace {

PresetEntry entry(const std::string& name) {
  PresetEntry e;
  e.name = name;
  e.tf = TransferFunction::defaultRamp(0.0, 1.0);
  return e;
}

TEST(PresetBrowser, FiltersByWordsAndSource) {
  const PresetEntry bone = entry("CT-Bone");
  const PresetEntry aaa = entry("CT-AAA");
  const PresetEntry mr = entry("MR-Default");
  const std::vector<BrowserItem> items = {
      {&bone, "built-in"}, {&aaa, "presets.xml"}, {&mr, "presets.xml"}};
  PresetBrowserState st;
  auto shown = [&] {
    std::string names;
    for (const auto& i : items) {
      if (presetMatches(i, st)) {
        names += i.entry->name + ";";
      }
    }
    return names;
  };
  EXPECT_EQ(shown(), "CT-Bone;CT-AAA;MR-Default;");
  st.filter = "ct";
  EXPECT_EQ(shown(), "CT-Bone;CT-AAA;");
  st.filter = "ct presets";  // every word, in the name or the source
  EXPECT_EQ(shown(), "CT-AAA;");
  st.filter.clear();
  st.source = "presets.xml";
  EXPECT_EQ(shown(), "CT-AAA;MR-Default;");
  st.filter = "BONE";
  EXPECT_EQ(shown(), "");
}

// Two rows that look alike say where each comes from; a name of its own shows alone.
TEST(PresetBrowser, RowsThatLookAlikeSayWhereTheyComeFrom) {
  const PresetEntry slicers = entry("CT-X-ray");
  PresetEntry mine = entry("ct-x-ray");
  mine.path = "/home/u/.config/tfstudio/presets/my xray turbo.json";
  const PresetEntry other = entry("MR-Default");
  const std::vector<BrowserItem> items = {
      {&slicers, "presets.xml"}, {&mine, "yours"}, {&other, "built-in"}};
  EXPECT_EQ(browserLabel(items, 0), "CT-X-ray  (presets.xml)");
  EXPECT_EQ(browserLabel(items, 1), "ct-x-ray  (yours: my xray turbo.json)");
  EXPECT_EQ(browserLabel(items, 2), "MR-Default");
}

// 184 maps in Lab are one note of one kind, with the maps it concerns; other kinds stay apart.
TEST(PresetBrowser, ImportNotesAreGroupedByKind) {
  std::vector<std::string> notes;
  for (int i = 0; i < 184; ++i) {
    notes.push_back("map" + std::to_string(i) +
                    ": ColorSpace Lab approximated by RGB interpolation between the points");
  }
  notes.push_back("Jet: indexed (categorical) colours imported as steps at their values");
  notes.push_back("a trailing comma was ignored");
  const auto groups = groupNotes(notes);
  ASSERT_EQ(groups.size(), 3u);
  EXPECT_EQ(groups[0].what, "ColorSpace Lab approximated by RGB interpolation between the points");
  EXPECT_EQ(groups[0].names.size(), 184u);
  EXPECT_EQ(groups[0].names.front(), "map0");
  EXPECT_EQ(groups[1].names, std::vector<std::string>{"Jet"});
  EXPECT_TRUE(groups[2].names.empty());
}

TEST(PresetBrowser, AClickPicksTheRow) {
  test::createTestImGuiContext(ImVec2(400, 400));
  const PresetEntry a = entry("first");
  const PresetEntry b = entry("second");
  const std::vector<BrowserItem> items = {{&a, "built-in"}, {&b, "built-in"}};
  PresetBrowserState st;
  ImVec2 rowTwo;
  int picked = -1;
  for (int f = 0; f < 5; ++f) {
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = rowTwo;
    io.MouseDown[0] = f == 3;
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(400, 400));
    ImGui::Begin("presets");
    const int clicked = drawPresetBrowser(items, st);
    // The second row's centre: two rows below the list's top.
    rowTwo = ImVec2(200, ImGui::GetItemRectMin().y +
                             1.5f * (ImGui::GetTextLineHeightWithSpacing() + 4.0f) + 8.0f);
    ImGui::End();
    ImGui::Render();
    if (clicked >= 0) {
      picked = clicked;
    }
  }
  EXPECT_EQ(picked, 1);
  ImGui::DestroyContext();
}

}  // namespace
}  // namespace tfs::ui
