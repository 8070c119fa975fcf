// The GUI's presets without a window: the user's folder is re-read only when its listing changes,
// a file of many maps is listed (not applied) and comes back at the next start unless it has gone,
// and a preset by name becomes the document's TF while a bad one leaves the TF as it was.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/preset_shelf.h"
#include "renderer/formats/tf/preset_io.h"

namespace tfs::app {
namespace {
namespace fs = std::filesystem;

fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::path(TFS_TEST_OUTPUT_DIR) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

const std::string kManyMaps = std::string(TFS_TF_FIXTURES) + "/paraview-ColorMaps.json";

TEST(PresetShelf, ReReadsTheUsersFolderOnlyWhenItsListingChanged) {
  const fs::path dir = freshDir("preset-shelf-user");
  TransferFunction tf = TransferFunction::defaultRamp(0.0, 1.0);
  tf.name = "first";
  savePreset(tf, (dir / "first.json").string());
  PresetShelf shelf;
  EXPECT_TRUE(shelf.rescanUser(dir, 0.0, true));
  ASSERT_EQ(shelf.user().size(), 1u);
  EXPECT_EQ(shelf.user()[0].name, "first");
  tf.name = "second";
  savePreset(tf, (dir / "second.json").string());
  EXPECT_FALSE(shelf.rescanUser(dir, 1.0, false)) << "within two seconds of the last look";
  EXPECT_EQ(shelf.user().size(), 1u);
  EXPECT_TRUE(shelf.rescanUser(dir, 3.5, false)) << "the listing changed";
  EXPECT_EQ(shelf.user().size(), 2u);
  EXPECT_FALSE(shelf.rescanUser(dir, 6.0, false)) << "the listing is the same";
  std::ofstream(dir / "broken.json") << "{ not json";
  EXPECT_TRUE(shelf.rescanUser(dir, 9.0, false));
  EXPECT_EQ(shelf.user().size(), 2u) << "a broken file is skipped";
  ASSERT_EQ(shelf.userErrors().size(), 1u);
  EXPECT_NE(shelf.userErrors()[0].find("broken.json"), std::string::npos) << shelf.userErrors()[0];
}

TEST(PresetShelf, AFileOfManyMapsIsListedUnderItsNameAndNotApplied) {
  PresetShelf shelf;
  Document doc;
  doc.tf = TransferFunction::defaultRamp(0.0, 1.0);
  doc.tf.name = "mine";
  std::vector<std::string> recent;
  const std::size_t before = shelf.items().size();
  const PresetShelf::Loaded loaded = shelf.load(kManyMaps, doc, recent);
  EXPECT_TRUE(loaded.listed);
  EXPECT_GT(loaded.maps, 1u);
  EXPECT_EQ(doc.tf.name, "mine") << "none of its maps is applied";
  EXPECT_TRUE(shelf.selectTab);
  EXPECT_EQ(shelf.browser.source, "paraview-ColorMaps.json");
  ASSERT_EQ(recent.size(), 1u);
  EXPECT_EQ(recent[0], kManyMaps);
  const std::vector<ui::BrowserItem> items = shelf.items();
  EXPECT_EQ(items.size(), before + loaded.maps);
  EXPECT_EQ(items.back().source, "paraview-ColorMaps.json");
  shelf.load(kManyMaps, doc, recent);
  EXPECT_EQ(shelf.items().size(), before + loaded.maps) << "loaded again: listed once";
  EXPECT_EQ(recent.size(), 1u);
}

TEST(PresetShelf, TheNextStartListsTheFilesAgainExceptOneThatHasGone) {
  PresetShelf shelf;
  std::vector<std::string> recent = {kManyMaps, "/no/such/ColorMaps.json"};
  shelf.reimport(recent);
  EXPECT_EQ(recent, std::vector<std::string>{kManyMaps});
  EXPECT_GT(shelf.items().size(), shelf.builtIn().size());
}

TEST(PresetShelf, APresetByNameBecomesTheTfAndABadOneChangesNothing) {
  PresetShelf shelf;
  ASSERT_FALSE(shelf.builtIn().empty());
  const PresetEntry& entry = shelf.builtIn().front();
  Document doc;
  doc.tf = TransferFunction::defaultRamp(0.0, 1.0);
  doc.tf.name = "mine";
  std::vector<std::string> recent;
  EXPECT_THROW(shelf.load("/no/such/preset.json", doc, recent), std::exception);
  EXPECT_EQ(doc.tf.name, "mine");
  EXPECT_TRUE(doc.tfIsDefault);
  const PresetShelf::Loaded loaded = shelf.load(entry.name, doc, recent);
  EXPECT_FALSE(loaded.listed);
  EXPECT_EQ(doc.tf.name, entry.name);
  EXPECT_FALSE(doc.tfIsDefault);
  EXPECT_EQ(shelf.lastPath, entry.name);
  EXPECT_TRUE(recent.empty()) << "only files of many maps are re-listed";

  Document other;
  shelf.apply(entry, other);
  EXPECT_EQ(other.tf.name, entry.name);
  EXPECT_FALSE(other.tfIsDefault);
  EXPECT_EQ(shelf.lastPath, entry.path);
}

TEST(PresetShelf, AtThePresetRangeAParaViewMapKeepsItsValues) {
  const fs::path dir = freshDir("preset-shelf-range");
  const std::string file = (dir / "ct.json").string();
  std::ofstream(file) << R"([{"Name": "ct", "RGBPoints": [-200, 0, 0, 0, 600, 1, 1, 1],
      "Points": [-200, 0, 0.5, 0, 100, 0.2, 0.5, 0, 600, 0.8, 0.5, 0]}])";
  PresetShelf shelf;
  std::vector<std::string> recent;
  Document doc;
  shelf.load(file, doc, recent);
  EXPECT_EQ(doc.tf.space, TfSpace::Normalized) << "stretched to the data by default";
  shelf.presetRange = true;
  shelf.load(file, doc, recent);
  ASSERT_EQ(doc.tf.space, TfSpace::Data);
  ASSERT_EQ(doc.tf.opacity.size(), 3u);
  EXPECT_NEAR(doc.tf.opacity[1].x, 100.0, 1e-9);
  EXPECT_NEAR(doc.tf.sampleOpacity(100.0), 0.2, 1e-12);
}

}  // namespace
}  // namespace tfs::app
