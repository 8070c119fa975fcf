// Helpers shared by the GUI's end-to-end tests.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace tfs::test {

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
