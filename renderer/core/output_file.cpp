#include "renderer/core/output_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

#include "renderer/core/error.h"

namespace tfs {

namespace fs = std::filesystem;

namespace {

std::string folderOf(const std::string& path) {
  const fs::path folder = fs::path(path).parent_path();
  return folder.empty() ? "." : folder.string();
}

/// `path` with every symlink along the chain at its last component followed (at most 40 hops,
/// as the kernel allows); a dangling link gives the path it names.
std::string followLinks(const std::string& given) {
  std::string path = given;
  for (int hop = 0; hop < 40; ++hop) {
    struct stat st {};
    if (::lstat(path.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) {
      return path;
    }
    std::vector<char> buf(static_cast<std::size_t>(st.st_size > 0 ? st.st_size : 255) + 1);
    const ssize_t n = ::readlink(path.c_str(), buf.data(), buf.size() - 1);
    if (n < 0) {
      return path;
    }
    const fs::path link(std::string(buf.data(), static_cast<std::size_t>(n)));
    path = link.is_absolute() ? link.string() : (fs::path(folderOf(path)) / link).string();
  }
  throw InputError(given + ": too many levels of symbolic links");
}

const char* tempFolder() {
  const char* t = std::getenv("TMPDIR");
  return t != nullptr && *t != '\0' ? t : "/tmp";
}

std::string errnoText() { return std::strerror(errno); }

bool writeAll(int fd, const void* data, std::size_t size, std::string& why) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(fd, p, size);
    if (n < 0) {
      if (errno == EINTR) {
        continue;
      }
      why = errnoText();
      return false;
    }
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

/// Opens a device or FIFO for writing through: no O_CREAT, no O_TRUNC; O_NONBLOCK only for the
/// open, so that a FIFO nobody reads is refused (ENXIO) instead of waiting forever.
int openStream(const std::string& given, const OutputTarget& t) {
  const int fd = ::open(t.path.c_str(), O_WRONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) {
    if (errno == ENXIO) {
      throw InputError(given + ": cannot write: a FIFO that no process reads");
    }
    throw Error(given + ": cannot write: " + errnoText());
  }
  const int flags = ::fcntl(fd, F_GETFL);
  if (flags >= 0) {
    ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
  }
  return fd;
}

}  // namespace

OutputTarget checkOutput(const std::string& given) {
  if (given.empty()) {
    throw InputError("an empty output path");
  }
  OutputTarget t;
  t.path = followLinks(given);
  const std::string shown = t.path == given ? given : given + " (-> " + t.path + ")";
  struct stat st {};
  if (::stat(t.path.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) {
      throw InputError(shown + ": is a folder, not a file to write");
    }
    if (S_ISSOCK(st.st_mode)) {
      throw InputError(shown + ": is a socket, not a file to write");
    }
    if (!S_ISREG(st.st_mode)) {
      t.stream = true;  // a device or FIFO: written through
      t.tempDir = tempFolder();
      if (::access(t.path.c_str(), W_OK) != 0) {
        throw InputError(shown + ": is not writable");
      }
      return t;
    }
  }
  const std::string dir = folderOf(t.path);
  struct stat dst {};
  if (::stat(dir.c_str(), &dst) != 0 || !S_ISDIR(dst.st_mode)) {
    throw InputError(shown + ": the folder " + dir + " does not exist");
  }
  if (::access(dir.c_str(), W_OK | X_OK) != 0) {
    throw InputError(shown + ": the folder " + dir + " is not writable");
  }
  t.tempDir = dir;
  return t;
}

OutputTarget outputTargetForWriting(const std::string& path) {
  try {
    return checkOutput(path);
  } catch (const InputError& e) {
    throw Error(e.what());
  }
}

void writeOutput(const std::string& path, const void* data, std::size_t size) {
  const OutputTarget t = outputTargetForWriting(path);
  std::string why;
  if (t.stream) {
    const int fd = openStream(path, t);
    const bool ok = writeAll(fd, data, size, why);
    ::close(fd);
    if (!ok) {
      throw Error(path + ": cannot write: " + why);
    }
    return;
  }
  const fs::path target(t.path);
  std::string tmpl =
      (fs::path(t.tempDir) / ("." + target.filename().string() + ".tmp-XXXXXX")).string();
  const int fd = ::mkstemp(tmpl.data());
  if (fd < 0) {
    throw Error(path + ": cannot create a temporary file in " + t.tempDir + ": " + errnoText());
  }
  bool ok = writeAll(fd, data, size, why);
  if (ok && ::fsync(fd) != 0) {
    ok = false;
    why = errnoText();
  }
  if (::close(fd) != 0 && ok) {
    ok = false;
    why = errnoText();
  }
  // mkstemp makes the file 0600; an output is an ordinary document.
  ::chmod(tmpl.c_str(), 0644);
  if (ok && std::rename(tmpl.c_str(), t.path.c_str()) != 0) {
    ok = false;
    why = errnoText();
  }
  if (!ok) {
    ::unlink(tmpl.c_str());
    throw Error(path + ": cannot write: " + why);
  }
}

void placeOutput(const std::string& temporary, const OutputTarget& t) {
  if (!t.stream) {
    std::error_code ec;
    fs::rename(temporary, t.path, ec);
    if (ec) {
      fs::remove(temporary, ec);
      throw Error(t.path + ": cannot move the finished file into place: " + ec.message());
    }
    return;
  }
  // A device or FIFO: copy the finished bytes through it.
  const int in = ::open(temporary.c_str(), O_RDONLY | O_CLOEXEC);
  if (in < 0) {
    throw Error(t.path + ": cannot read back " + temporary + ": " + errnoText());
  }
  const int out = openStream(t.path, t);
  std::vector<char> buf(1 << 16);
  std::string why;
  bool ok = true;
  for (;;) {
    const ssize_t n = ::read(in, buf.data(), buf.size());
    if (n < 0 && errno == EINTR) {
      continue;
    }
    if (n <= 0) {
      ok = n == 0;
      why = n < 0 ? errnoText() : "";
      break;
    }
    if (!writeAll(out, buf.data(), static_cast<std::size_t>(n), why)) {
      ok = false;
      break;
    }
  }
  ::close(in);
  ::close(out);
  ::unlink(temporary.c_str());
  if (!ok) {
    throw Error(t.path + ": cannot write: " + why);
  }
}

}  // namespace tfs
