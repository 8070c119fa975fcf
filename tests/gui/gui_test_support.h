// Helpers shared by the GUI's end-to-end tests.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace tfs::test {

/// TFS_TEST_TIMEOUT_FACTOR (1 unless set, at least 1): every wait for a file, a process or a log
/// line gives up after its time times this, so that a loaded machine only makes a test slower.
inline int timeoutFactor() {
  const char* f = std::getenv("TFS_TEST_TIMEOUT_FACTOR");
  const int n = f != nullptr ? std::atoi(f) : 1;
  return n > 1 ? n : 1;
}

/// Runs `cmd` through the shell; returns what it printed and sets `rc` to its exit status (-1
/// when it did not run or did not exit).
inline std::string runCommand(const std::string& cmd, int& rc) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) {
    rc = -1;
    return out;
  }
  char buf[512];
  while (fgets(buf, sizeof buf, p) != nullptr) {
    out += buf;
  }
  const int status = pclose(p);
  rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
}

}  // namespace tfs::test
