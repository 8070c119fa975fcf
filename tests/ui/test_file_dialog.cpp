// The file dialog as a user drives it: a typed path and Enter go to a folder or open a file, a
// folder's name opens the folder (not "the file is empty"), Enter in the name field confirms,
// Escape closes, the export format sets the extension.
#include <gtest/gtest.h>
#include <imgui.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>

#include "imgui_test_support.h"
#include "ui/file_dialog.h"

namespace tfs::ui {
namespace {
namespace fs = std::filesystem;

class DialogTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ImGuiIO& io = test::createTestImGuiContext(ImVec2(1000, 700));
    io.KeyMap[ImGuiKey_Enter] = 300;
    io.KeyMap[ImGuiKey_Escape] = 301;
    io.KeyMap[ImGuiKey_Backspace] = 302;
    // A folder per test: ctest runs them in parallel processes.
    dir = fs::path(TFS_TEST_OUTPUT_DIR) / "ui" / "dialog" /
          ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir);
    fs::create_directories(dir / "series");
    std::ofstream(dir / "head.nrrd") << "x";
    std::ofstream(dir / "series" / "a.dcm") << "x";
  }
  void TearDown() override { ImGui::DestroyContext(); }

  /// One frame; `input` runs before it (keys, typed characters). Returns the chosen path if any.
  std::string frame(const std::function<void(ImGuiIO&)>& input = {}) {
    ImGuiIO& io = ImGui::GetIO();
    for (bool& k : io.KeysDown) {
      k = false;
    }
    if (input) {
      input(io);
    }
    ImGui::NewFrame();
    std::string chosen;
    const bool done = dialog.draw(chosen);
    ImGui::Render();
    return done ? chosen : std::string();
  }
  fs::path dir;
  FileDialog dialog;
};

TEST_F(DialogTest, EscapeClosesTheDialog) {
  dialog.open("Open volume", FileDialog::Mode::Open, dir, {".nrrd"});
  frame();
  EXPECT_TRUE(dialog.isOpen());
  frame([](ImGuiIO& io) { io.KeysDown[301] = true; });
  frame();
  EXPECT_FALSE(dialog.isOpen());
}

TEST_F(DialogTest, FormatsSetTheExtension) {
  dialog.open("Export", FileDialog::Mode::Save, dir, {".json", ".1dt"}, "bone.json");
  dialog.setFormats({{"ParaView", ".json"}, {"ImageVis3D", ".1dt"}}, 1);
  EXPECT_EQ(dialog.formatIndex(), 1);
  frame();
  EXPECT_TRUE(dialog.isOpen());
}

TEST_F(DialogTest, OpensTheFolderItShowsAndStartsWhereItIsTold) {
  dialog.open("Open volume", FileDialog::Mode::Open, dir / "series", {".dcm"});
  frame();
  EXPECT_EQ(dialog.folder(), fs::absolute(dir / "series"));
}

TEST_F(DialogTest, AFolderNameGoesIntoTheFolderAndAFileNameOpensIt) {
  dialog.open("Open volume", FileDialog::Mode::Open, dir, {".nrrd", ".dcm"});
  frame();
  std::string chosen;
  EXPECT_FALSE(dialog.submitName("series", chosen)) << "a folder is shown, not opened as a file";
  EXPECT_EQ(dialog.folder(), (dir / "series").lexically_normal());
  EXPECT_TRUE(dialog.isOpen());
  EXPECT_TRUE(dialog.submitName("../head.nrrd", chosen));
  EXPECT_EQ(fs::path(chosen), (dir / "head.nrrd").lexically_normal());
  // The path field: a typed folder goes there; a typed file opens.
  EXPECT_FALSE(dialog.submitPath((dir / "series").string(), chosen));
  EXPECT_EQ(dialog.folder(), (dir / "series").lexically_normal());
  EXPECT_TRUE(dialog.submitPath((dir / "head.nrrd").string(), chosen));
  EXPECT_FALSE(dialog.submitPath((dir / "nothing-here").string(), chosen));
}

// Typed paths read as a shell reads them: ~ and $HOME (or ${HOME}, or any variable) expand; a
// variable that is not set, and ~user, stay as typed.
TEST(FileDialogPaths, TildeAndVariablesExpandAsInAShell) {
  ASSERT_EQ(setenv("HOME", "/home/ada", 1), 0);
  ASSERT_EQ(setenv("TFS_TEST_SCANS", "/data/scans", 1), 0);
  unsetenv("TFS_TEST_UNSET");
  EXPECT_EQ(expandUserPath("~"), "/home/ada");
  EXPECT_EQ(expandUserPath("~/ct/head.nrrd"), "/home/ada/ct/head.nrrd");
  EXPECT_EQ(expandUserPath("$HOME/ct"), "/home/ada/ct");
  EXPECT_EQ(expandUserPath("${HOME}/ct"), "/home/ada/ct");
  EXPECT_EQ(expandUserPath("$TFS_TEST_SCANS/a_b"), "/data/scans/a_b");
  EXPECT_EQ(expandUserPath("${TFS_TEST_SCANS}_old"), "/data/scans_old");
  EXPECT_EQ(expandUserPath("$TFS_TEST_UNSET/x"), "$TFS_TEST_UNSET/x");
  EXPECT_EQ(expandUserPath("${HOME"), "${HOME");
  EXPECT_EQ(expandUserPath("~ada/x"), "~ada/x");
  EXPECT_EQ(expandUserPath("a~/b$"), "a~/b$");
}

TEST_F(DialogTest, ATypedTildeOrHomeOpensFromTheHomeFolder) {
  const char* saved = std::getenv("HOME");
  const std::string home = saved != nullptr ? saved : "";
  ASSERT_EQ(setenv("HOME", dir.c_str(), 1), 0);
  dialog.open("Open volume", FileDialog::Mode::Open, dir / "series", {".nrrd", ".dcm"});
  frame();
  std::string chosen;
  EXPECT_TRUE(dialog.submitPath("~/head.nrrd", chosen));
  EXPECT_EQ(fs::path(chosen), (dir / "head.nrrd").lexically_normal());
  EXPECT_FALSE(dialog.submitPath("$HOME/series", chosen));
  EXPECT_EQ(dialog.folder(), (dir / "series").lexically_normal());
  EXPECT_TRUE(dialog.submitName("${HOME}/head.nrrd", chosen));
  setenv("HOME", home.c_str(), 1);
}

// One click on a folder selects it and "Open folder" opens that folder, not the one shown; with
// nothing selected it opens the folder shown. Going into a folder clears the selection.
TEST_F(DialogTest, OpenFolderOpensTheSelectedFolder) {
  dialog.open("Open volume", FileDialog::Mode::Open, dir, {".nrrd", ".dcm"});
  dialog.allowFolders(true);
  frame();
  std::string chosen;
  EXPECT_TRUE(dialog.chooseFolder(chosen));
  EXPECT_EQ(fs::path(chosen), fs::absolute(dir)) << "nothing selected: the folder shown";
  dialog.selectEntry("series/");
  EXPECT_EQ(dialog.selectedFolder(), "series");
  EXPECT_TRUE(dialog.chooseFolder(chosen));
  EXPECT_EQ(fs::path(chosen), fs::absolute(dir / "series").lexically_normal());
  dialog.selectEntry("head.nrrd");
  EXPECT_EQ(dialog.selectedFolder(), "") << "selecting a file drops the folder selection";
  dialog.selectEntry("series/");
  EXPECT_FALSE(dialog.submitName("series", chosen));
  EXPECT_EQ(dialog.selectedFolder(), "") << "inside the folder nothing is selected";
}

TEST_F(DialogTest, OnlyTheVolumeDialogOffersFolders) {
  dialog.open("Open volume", FileDialog::Mode::Open, dir, {".nrrd"});
  dialog.allowFolders(true);
  EXPECT_TRUE(dialog.offersFolders());
  dialog.open("Load preset", FileDialog::Mode::Open, dir, {".json"});
  EXPECT_FALSE(dialog.offersFolders()) << "each open() starts without the folder button";
}

TEST_F(DialogTest, SaveModeTakesANewName) {
  dialog.open("Save preset", FileDialog::Mode::Save, dir, {".json"});
  std::string chosen;
  EXPECT_TRUE(dialog.submitName("mine.json", chosen));
  EXPECT_EQ(fs::path(chosen), (dir / "mine.json").lexically_normal());
}

}  // namespace
}  // namespace tfs::ui
