// Guards every reader uses before opening a path: a FIFO, a device or a socket would block a
// read forever or never end, so only regular files are opened.
#pragma once

#include <sys/stat.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fstream>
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

/// The most bytes a text file is read into memory whole: presets, scenes, animation files, other
/// programs' TF files, the configuration and the autosaves. Far above any real one (a preset of
/// 256 widgets is under 100 KiB), so that a huge or sparse file is refused before it is read.
inline constexpr std::uintmax_t kMaxTextFileBytes = std::uintmax_t{64} << 20;

/// All of `path`, a regular file of at most `maxBytes` (checked before reading, and again while
/// reading, should it grow). Throws InputError "PATH: ..." naming the problem.
inline std::string readTextFile(const std::string& path, const char* what,
                                std::uintmax_t maxBytes = kMaxTextFileBytes) {
  requireRegularFile(path, what);
  const auto tooLarge = [&] {
    return InputError(path + ": larger than " + std::to_string(maxBytes >> 20) +
                      " MiB, the most a " + what + " file may hold");
  };
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && static_cast<std::uintmax_t>(st.st_size) > maxBytes) {
    throw tooLarge();
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path + ": cannot open " + what + ": " + std::strerror(errno));
  }
  std::string text;
  char chunk[65536];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
    if (text.size() > maxBytes) {
      throw tooLarge();
    }
  }
  return text;
}

}  // namespace tfs
