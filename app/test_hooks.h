// The switches and logs that tests and scripts/soak drive the GUI through (TFS_TEST_* and
// TFS_CHECK_TEXT_CLIPPING in the environment, --frame-log, --probe-log, --soak), kept in one place
// beside App's own state. Each is off unless a test asks for it.
#pragma once

#include <cstdio>
#include <memory>
#include <optional>

#include "app/soak_driver.h"

namespace tfs::app {

struct TestHooks {
  struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  using LogFile = std::unique_ptr<std::FILE, FileCloser>;

  /// The switches the environment sets: TFS_TEST_THROW_AT_FRAME (frame N throws),
  /// TFS_TEST_SLOW_FRAMES_MS (each frame sleeps this long), TFS_TEST_KEY_LOG (a log of the keys,
  /// double-clicks and popups ImGui sees), TFS_TEST_SHOW_SHORTCUTS, TFS_CHECK_TEXT_CLIPPING.
  /// A number that does not parse leaves its switch off.
  static TestHooks fromEnvironment();

  int throwAtFrame = -1;
  int slowFrameMs = 0;
  bool checkClipping = false;  ///< report clipped text at the screenshot
  bool showShortcuts = false;  ///< open Help › Shortcuts at the start
  LogFile keyLog;
  bool popupLogged = false;  ///< a popup was open when the key log last said
  LogFile frameLog;          ///< --frame-log
  LogFile probeLog;          ///< --probe-log
  /// --soak: random edits for `seconds`, then exit (scripts/soak).
  struct Soak {
    double seconds = 0.0;
    double start = -1.0;
    double lastReport = -1e9;
    std::optional<SoakDriver> driver;  ///< made when the soak starts
    long glErrors = 0;
  } soak;
};

}  // namespace tfs::app
