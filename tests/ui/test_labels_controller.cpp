// The label map's controller without a window: a map opens only onto a volume of its grid (an
// error leaves the labels on show as they were), a table file is one undo step, a volume of
// another source drops the labels while the same one keeps them, and every change is counted.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>

#include "app/labels_controller.h"
#include "tests/ui/document_support.h"

namespace tfs::app {
namespace {

const std::string kMap = "synthetic:constant:16,16,16:3";

TEST(LabelsController, AMapOpensOnlyOntoAVolumeOfItsGrid) {
  LabelsController c;
  Document empty;
  EXPECT_THROW(c.open(empty, kMap, "", std::nullopt, LabelMode::Mask), std::exception)
      << "no volume yet";
  Document doc = test::documentOf("synthetic:sphere:16");
  const std::uint64_t v0 = c.version();
  const std::string said = c.open(doc, kMap, "", std::nullopt, LabelMode::Off);
  EXPECT_NE(said.find("1 ids"), std::string::npos) << said;
  ASSERT_TRUE(doc.labels);
  EXPECT_EQ(doc.labelMode, LabelMode::Off);
  EXPECT_EQ(doc.labelsSpec, kMap);
  EXPECT_GT(c.version(), v0);
  const auto shown = doc.labels;
  try {
    c.open(doc, "synthetic:constant:8,8,8:1", "", std::nullopt, LabelMode::Mask);
    ADD_FAILURE() << "a map of another grid opened";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("8x8x8"), std::string::npos) << e.what();
  }
  EXPECT_EQ(doc.labels, shown) << "the labels on show stay";
  EXPECT_EQ(doc.labelMode, LabelMode::Off);
  c.close(doc);
  EXPECT_FALSE(doc.labels);
  EXPECT_TRUE(doc.labelsSpec.empty());
}

TEST(LabelsController, ATableFileIsOneUndoStepAndABadOneChangesNothing) {
  const std::filesystem::path dir = std::filesystem::path(TFS_TEST_OUTPUT_DIR) / "labels-ctl";
  std::filesystem::create_directories(dir);
  const std::string good = (dir / "good.ctbl").string();
  const std::string bad = (dir / "bad.ctbl").string();
  std::ofstream(good) << "# Slicer colour table\n3 liver 200 100 50 255\n";
  std::ofstream(bad) << "3 liver two hundred\n";
  LabelsController c;
  Document doc = test::documentOf("synthetic:sphere:16");
  EXPECT_THROW(c.loadTable(doc, good), std::exception) << "no map yet";
  c.open(doc, kMap, "", std::nullopt, LabelMode::Mask);
  const LabelTable before = doc.labelTable;
  EXPECT_THROW(c.loadTable(doc, bad), std::exception);
  EXPECT_TRUE(c.panel.undo.empty());
  c.loadTable(doc, good);
  ASSERT_EQ(c.panel.undo.size(), 1u);
  EXPECT_EQ(doc.labelTablePath, good);
  ASSERT_EQ(doc.labelTable.entries.count(3), 1u);
  EXPECT_EQ(doc.labelTable.entries.at(3).name, "liver");
  EXPECT_TRUE(c.panel.undo.back() == before);
}

TEST(LabelsController, AnotherVolumeDropsTheLabelsAndTheSameOneKeepsThem) {
  LabelsController c;
  Document doc = test::documentOf("synthetic:sphere:16");
  EXPECT_EQ(c.afterLoad(doc, true), LabelsController::AfterLoad::None);
  c.open(doc, kMap, "", std::nullopt, LabelMode::Mask);
  EXPECT_EQ(c.afterLoad(doc, false), LabelsController::AfterLoad::Keep);
  EXPECT_EQ(c.afterLoad(doc, true), LabelsController::AfterLoad::Close);
  c.pending = SceneLabels{kMap, "", std::nullopt, LabelMode::Mask};
  EXPECT_EQ(c.afterLoad(doc, true), LabelsController::AfterLoad::OpenPending)
      << "labels asked for open, whatever was on show";
}

}  // namespace
}  // namespace tfs::app
