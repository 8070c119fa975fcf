// The GUI's test switches come from the environment only when set, and a number that does not
// parse leaves its switch off (a typo in a test's environment must not make frame 0 throw).
#include <gtest/gtest.h>

#include <cstdlib>

#include "app/test_hooks.h"

namespace tfs::app {
namespace {

TEST(TestHooks, SwitchesAreOffUnlessTheEnvironmentSetsThem) {
  ::unsetenv("TFS_TEST_THROW_AT_FRAME");
  ::unsetenv("TFS_TEST_SLOW_FRAMES_MS");
  ::unsetenv("TFS_CHECK_TEXT_CLIPPING");
  ::unsetenv("TFS_TEST_SHOW_SHORTCUTS");
  ::unsetenv("TFS_TEST_KEY_LOG");
  const TestHooks off = TestHooks::fromEnvironment();
  EXPECT_EQ(off.throwAtFrame, -1);
  EXPECT_EQ(off.slowFrameMs, 0);
  EXPECT_FALSE(off.checkClipping);
  EXPECT_FALSE(off.showShortcuts);
  EXPECT_FALSE(off.keyLog);

  ::setenv("TFS_TEST_THROW_AT_FRAME", "12", 1);
  ::setenv("TFS_TEST_SLOW_FRAMES_MS", "40ms", 1);
  ::setenv("TFS_CHECK_TEXT_CLIPPING", "1", 1);
  const TestHooks on = TestHooks::fromEnvironment();
  EXPECT_EQ(on.throwAtFrame, 12);
  EXPECT_EQ(on.slowFrameMs, 0) << "\"40ms\" is not a number";
  EXPECT_TRUE(on.checkClipping);
  ::setenv("TFS_TEST_THROW_AT_FRAME", "-3", 1);
  EXPECT_EQ(TestHooks::fromEnvironment().throwAtFrame, -1);
  ::unsetenv("TFS_TEST_THROW_AT_FRAME");
  ::unsetenv("TFS_TEST_SLOW_FRAMES_MS");
  ::unsetenv("TFS_CHECK_TEXT_CLIPPING");
}

}  // namespace
}  // namespace tfs::app
