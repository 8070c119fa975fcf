// Guards every reader uses before opening a path: a FIFO, a device or a socket would block a
// read forever or never end, so only regular files are opened.
#pragma once

#include <sys/stat.h>

#include <string>

#include "renderer/core/error.h"

namespace tfs {

/// Throws InputError "PATH: ..." unless `path` is a regular file (after symlinks). `what` names
/// what the file was to be ("volume", "transfer function", "detached data file").
inline void requireRegularFile(const std::string& path, const char* what) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    return;  // missing or unreadable: the opener's own error says which
  }
  if (S_ISDIR(st.st_mode)) {
    throw InputError(path + ": is a folder, not a " + what + " file");
  }
  if (!S_ISREG(st.st_mode)) {
    const char* kind = S_ISFIFO(st.st_mode)   ? "a FIFO"
                       : S_ISCHR(st.st_mode)  ? "a character device"
                       : S_ISBLK(st.st_mode)  ? "a block device"
                       : S_ISSOCK(st.st_mode) ? "a socket"
                                              : "not a regular file";
    throw InputError(path + ": is " + std::string(kind) + ", not a " + what +
                     " file (only regular files are read, so that nothing blocks)");
  }
}

}  // namespace tfs
