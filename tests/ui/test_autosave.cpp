// The autosaver's file: written once a snapshot has settled, kept while it does not change,
// removed when there is nothing to keep (the keyframes' autosave when the last one goes).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "app/autosave.h"

namespace fs = std::filesystem;

namespace tfs::app {
namespace {

std::string contents(const fs::path& file) {
  std::ifstream in(file);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(Autosaver, WritesASettledSnapshotAndRemovesTheFileWhenThereIsNothingToKeep) {
  const fs::path dir = fs::temp_directory_path() / "tfs-autosaver-test";
  fs::remove_all(dir);
  Autosaver saver(dir / "session-1.animation.json", 1.0);
  EXPECT_FALSE(saver.tick(0.0, ""));  // nothing yet: no file
  EXPECT_FALSE(fs::exists(saver.file()));
  EXPECT_FALSE(saver.tick(1.0, "{\"a\": 1}"));  // seen, not settled
  EXPECT_FALSE(saver.tick(1.5, "{\"a\": 1}"));
  EXPECT_TRUE(saver.tick(2.0, "{\"a\": 1}"));
  EXPECT_EQ(contents(saver.file()), "{\"a\": 1}");
  EXPECT_FALSE(saver.tick(5.0, "{\"a\": 1}"));  // unchanged: not written again
  EXPECT_FALSE(saver.tick(6.0, ""));            // the last keyframe went: not settled yet
  EXPECT_TRUE(fs::exists(saver.file()));
  EXPECT_TRUE(saver.tick(7.0, ""));
  EXPECT_FALSE(fs::exists(saver.file()));
  EXPECT_FALSE(saver.tick(9.0, ""));
  EXPECT_FALSE(saver.tick(9.0, "{\"a\": 2}"));  // keyframes again: written once settled
  EXPECT_TRUE(saver.tick(10.0, "{\"a\": 2}"));
  EXPECT_EQ(contents(saver.file()), "{\"a\": 2}");
  fs::remove_all(dir);
}

TEST(Autosaver, TheKeyframesLieBesideTheirSessionsScene) {
  EXPECT_EQ(autosaveAnimationPath(fs::path("/c/autosave/session-42.scene.json")),
            fs::path("/c/autosave/session-42.animation.json"));
}

}  // namespace
}  // namespace tfs::app
