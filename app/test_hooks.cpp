#include "app/test_hooks.h"

#include <charconv>
#include <cstdlib>
#include <cstring>

namespace tfs::app {

namespace {

/// The variable `name` as a whole non-negative number; `fallback` when unset or not one.
int numberFrom(const char* name, int fallback) {
  const char* text = std::getenv(name);
  if (text == nullptr) {
    return fallback;
  }
  int value = 0;
  const char* end = text + std::strlen(text);
  const auto [ptr, ec] = std::from_chars(text, end, value);
  return ec == std::errc() && ptr == end && value >= 0 ? value : fallback;
}

}  // namespace

TestHooks TestHooks::fromEnvironment() {
  TestHooks h;
  h.throwAtFrame = numberFrom("TFS_TEST_THROW_AT_FRAME", -1);
  h.slowFrameMs = numberFrom("TFS_TEST_SLOW_FRAMES_MS", 0);
  h.checkClipping = std::getenv("TFS_CHECK_TEXT_CLIPPING") != nullptr;
  h.showShortcuts = std::getenv("TFS_TEST_SHOW_SHORTCUTS") != nullptr;
  if (const char* log = std::getenv("TFS_TEST_KEY_LOG"); log != nullptr) {
    h.keyLog.reset(std::fopen(log, "w"));
  }
  return h;
}

}  // namespace tfs::app
