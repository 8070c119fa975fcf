// The clipped-text finder that the GUI test runs over the app's windows: it must see a line
// wider than its window, lines below a window without a scroll bar, and a label drawn past its
// clip rectangle, and stay quiet when everything fits.
#include <gtest/gtest.h>
#include <imgui.h>

#include <functional>
#include <string>

#include "imgui_test_support.h"
#include "ui/text_clipping.h"

namespace tfs::ui {
namespace {

class ClippingTest : public ::testing::Test {
 protected:
  void SetUp() override {
    test::createTestImGuiContext(ImVec2(800, 600));
    ImGui::GetStyle().AntiAliasedLinesUseTex = false;
  }
  void TearDown() override { ImGui::DestroyContext(); }

  /// Draws `body` in a 200 x 100 window for three frames (the layout settles) and returns what
  /// the finder says of the last.
  std::vector<ClippedText> draw(const std::function<void()>& body,
                                ImGuiWindowFlags flags = ImGuiWindowFlags_None) {
    std::vector<ClippedText> found;
    for (int f = 0; f < 3; ++f) {
      ImGui::NewFrame();
      ImGui::SetNextWindowPos(ImVec2(10, 10));
      ImGui::SetNextWindowSize(ImVec2(200, 100));
      ImGui::Begin("panel", nullptr, flags);
      body();
      ImGui::End();
      ImGui::Render();
      found = findClippedText();
    }
    return found;
  }
};

TEST_F(ClippingTest, TextThatFitsIsNotReported) {
  EXPECT_TRUE(draw([] {
                ImGui::TextUnformatted("short");
                ImGui::Button("OK");
              }).empty());
}

TEST_F(ClippingTest, ALineWiderThanItsWindowIsReported) {
  const auto found = draw([] {
    ImGui::TextUnformatted("anterior / posterior view (face / back), far wider than the window");
  });
  ASSERT_FALSE(found.empty());
  EXPECT_EQ(found.front().window, "panel");
  EXPECT_NE(found.front().what.find("right edge"), std::string::npos) << found.front().what;
}

TEST_F(ClippingTest, LinesBelowAWindowWithoutAScrollBarAreReported) {
  const auto found = draw(
      [] {
        for (int i = 0; i < 12; ++i) {
          ImGui::Text("line %d", i);
        }
      },
      ImGuiWindowFlags_NoScrollbar);
  ASSERT_FALSE(found.empty());
  EXPECT_NE(found.front().what.find("bottom edge"), std::string::npos) << found.front().what;
  const auto scrolls = draw([] {
    for (int i = 0; i < 12; ++i) {
      ImGui::Text("line %d", i);
    }
  });
  EXPECT_TRUE(scrolls.empty()) << "a window that scrolls shows every line: "
                               << (scrolls.empty() ? "" : scrolls.front().what);
}

TEST_F(ClippingTest, TabsThatTheBarShrinksAreReportedAndTabsThatFitAreNot) {
  auto tabs = [](std::initializer_list<const char*> names) {
    return [names] {
      if (ImGui::BeginTabBar("tabs")) {
        for (const char* name : names) {
          if (ImGui::BeginTabItem(name)) {
            ImGui::EndTabItem();
          }
        }
        ImGui::EndTabBar();
      }
    };
  };
  EXPECT_TRUE(draw(tabs({"One", "Two"})).empty());
  const auto found = draw(tabs({"Presets", "Render", "Camera", "Compare", "Animation"}));
  ASSERT_FALSE(found.empty()) << "five tabs in a 200-pixel window";
  EXPECT_NE(found.front().what.find("shrunk"), std::string::npos) << found.front().what;
}

TEST_F(ClippingTest, ALabelDrawnPastItsClipRectangleIsReported) {
  const auto found = draw([] {
    // An axis label placed by hand at the right end, as the TF editor's "3000" was.
    const ImVec2 at = ImGui::GetCursorScreenPos();
    ImGui::GetWindowDrawList()->AddText(ImVec2(at.x + 170.0f, at.y), IM_COL32_WHITE, "3000");
  });
  ASSERT_FALSE(found.empty());
  EXPECT_NE(found.front().what.find("glyph"), std::string::npos) << found.front().what;
}

}  // namespace
}  // namespace tfs::ui
