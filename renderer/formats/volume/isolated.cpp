#include "renderer/formats/volume/isolated.h"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <new>
#include <sstream>

#include "renderer/core/error.h"
#include "renderer/core/text_util.h"
#include "renderer/formats/volume/io_util.h"

// AddressSanitizer (gcc says __SANITIZE_ADDRESS__, clang __has_feature) needs its address space.
#if defined(__SANITIZE_ADDRESS__)
#define TFS_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TFS_UNDER_ASAN 1
#endif
#endif

namespace tfs::detail {

void writeAll(int fd, const void* data, std::size_t n) {
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0 && errno == EINTR) {
      continue;
    }
    if (w <= 0) {
      ::_exit(3);  // the parent is gone or cancelled the load
    }
    p += w;
    n -= static_cast<std::size_t>(w);
  }
}

bool readAll(int fd, void* data, std::size_t n) {
  char* p = static_cast<char*>(data);
  while (n > 0) {
    const ssize_t r = ::read(fd, p, n);
    if (r < 0 && errno == EINTR) {
      continue;
    }
    if (r <= 0) {
      return false;
    }
    p += r;
    n -= static_cast<std::size_t>(r);
  }
  return true;
}

void writeString(int fd, const std::string& s) {
  const std::uint64_t n = s.size();
  writeAll(fd, &n, sizeof n);
  writeAll(fd, s.data(), s.size());
}

bool readString(int fd, std::string& s, std::uint64_t limit) {
  std::uint64_t n = 0;
  if (!readAll(fd, &n, sizeof n) || n > limit) {
    return false;
  }
  s.resize(n);
  return readAll(fd, s.data(), n);
}

namespace {
/// Whether a sanitizer report in `text` names our sources (renderer/) in its error line (UBSan)
/// or in its first three stack frames (ASan).
bool sanitizerBlamesUs(const std::string& text) {
  // A source location of ours ("/renderer/....cpp:12:3"), not a binary's path in the frame.
  auto ours = [](const std::string& line) {
    const std::size_t at = line.find("/renderer/");
    return at != std::string::npos && (line.find(".cpp:", at) != std::string::npos ||
                                       line.find(".h:", at) != std::string::npos);
  };
  std::istringstream in(text);
  std::string line;
  int frames = -1;  // counting frames after an ASan error line
  while (std::getline(in, line)) {
    if (line.find("runtime error:") != std::string::npos && ours(line)) {
      return true;
    }
    if (line.find("ERROR: AddressSanitizer") != std::string::npos) {
      frames = 0;
    } else if (frames >= 0 && line.find("    #") == 0) {
      if (ours(line)) {
        return true;
      }
      if (++frames == 3) {
        frames = -1;
      }
    }
  }
  return false;
}
}  // namespace

std::string readerHelperPath() {
  std::error_code ec;
  if (const char* env = std::getenv("TFS_READER"); env != nullptr && *env != '\0') {
    return std::filesystem::is_regular_file(env, ec) ? env : "";
  }
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const auto beside = self.parent_path() / "tfs-reader";
    if (std::filesystem::is_regular_file(beside, ec)) {
      return beside.string();
    }
  }
#ifdef TFS_READER_BUILD_PATH
  if (std::filesystem::is_regular_file(TFS_READER_BUILD_PATH, ec)) {
    return TFS_READER_BUILD_PATH;
  }
#endif
  return {};
}

ChildProcess::ChildProcess(const std::vector<std::string>& helperArgs,
                           const std::function<void(int)>& body) {
  // Everything the child needs is prepared before the fork: after it, only exec (or the body).
  const std::string helper = readerHelperPath();
  std::vector<std::string> args;
  args.push_back(helper);
  args.insert(args.end(), helperArgs.begin(), helperArgs.end());
  std::vector<char*> argv;
  argv.reserve(args.size() + 1);
  for (auto& a : args) {
    argv.push_back(a.data());
  }
  argv.push_back(nullptr);
  int fds[2];
  if (::pipe(fds) != 0) {
    throw Error(std::string("cannot start a reader process: ") + std::strerror(errno));
  }
  // The child's stderr goes to a temporary file: the last line the library printed before it
  // died (its assertion) goes into the message.
  errors_ = std::tmpfile();
  pid_ = ::fork();
  if (pid_ < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw Error(std::string("cannot start a reader process: ") + std::strerror(errno));
  }
  // The helper's address space is bounded: a small corrupt file must not make a library allocate
  // gigabytes (OpenVDB took 11 GB and 90 s over a 10 KB mutant). 4 GiB plus 64 times the input,
  // room for any real volume the input can hold. Not under AddressSanitizer, which reserves
  // terabytes of address space for its shadow.
  std::uint64_t inputBytes = 0;
  for (std::size_t i = 1; i < args.size(); ++i) {
    std::error_code ec;
    const auto n = std::filesystem::file_size(args[i], ec);
    inputBytes += ec ? 0 : n;
  }
  const std::uint64_t limit = (std::uint64_t{4} << 30) + 64 * inputBytes;
  if (pid_ == 0) {
    ::close(fds[0]);
#ifndef TFS_UNDER_ASAN
    const rlimit bound{limit, limit};
    ::setrlimit(RLIMIT_AS, &bound);
#else
    (void)limit;
#endif
    if (errors_ != nullptr) {
      ::dup2(::fileno(errors_), STDERR_FILENO);
    }
    // The library's abort ends the child at once: no inherited crash handler (a fuzzer's, which
    // would report the child's death as its own) runs here.
    for (const int sig : {SIGABRT, SIGSEGV, SIGBUS, SIGILL, SIGFPE}) {
      std::signal(sig, SIG_DFL);
    }
    if (!helper.empty()) {
      ::dup2(fds[1], STDOUT_FILENO);
      ::close(fds[1]);
      ::execv(helper.c_str(), argv.data());
      ::_exit(4);  // exec failed
    }
    body(fds[1]);
    ::_exit(0);
  }
  ::close(fds[1]);
  fd_ = fds[0];
}

ChildProcess::~ChildProcess() {
  if (pid_ > 0) {
    ::kill(pid_, SIGKILL);
    finish();
  }
  ::close(fd_);
  if (errors_ != nullptr) {
    std::fclose(errors_);
  }
}

std::string ChildProcess::finish() {
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  // A sanitizer's report from the child that points into our own code (it runs there too) is a
  // bug of ours: passed on as a crash of this process, so that the sanitizer build and the
  // fuzzer see it. One inside the library (OpenVDB allocating what a file claims) is the kind of
  // failure the child is there to contain.
  if (const std::string all = errorText(); sanitizerBlamesUs(all)) {
    std::fputs(all.c_str(), stderr);
    std::abort();
  }
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    std::string fate = "signal " + std::to_string(sig) + " (" + strsignal(sig) + ")";
    if (const std::string said = lastErrorLine(); !said.empty()) {
      fate += ": " + said;
    }
    return fate;
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) != 0) {
    return "exit status " + std::to_string(WEXITSTATUS(status));
  }
  return {};
}

std::string ChildProcess::errorText() {
  if (errors_ == nullptr) {
    return {};
  }
  // Its last 64 KiB: the report or assertion is at the end.
  std::fseek(errors_, 0, SEEK_END);
  const long size = std::ftell(errors_);
  std::fseek(errors_, std::max(0L, size - 65536L), SEEK_SET);
  std::string text(static_cast<std::size_t>(std::min(size, 65536L)), '\0');
  text.resize(std::fread(text.data(), 1, text.size(), errors_));
  return text;
}

std::string ChildProcess::lastErrorLine() {
  std::string text = trim(errorText());
  const std::size_t nl = text.rfind('\n');
  std::string line = nl == std::string::npos ? text : text.substr(nl + 1);
  if (const std::size_t at = line.find("Assertion"); at != std::string::npos) {
    line = line.substr(at);  // without the program name, file and function signature
  }
  return line.size() > 200 ? line.substr(0, 200) + "..." : line;
}

namespace {

/// The fixed-size part of a volume on the wire (both ends are this same binary).
struct WireVolume {
  std::array<int, 3> dims;
  double spacing[3];
  int type;
  double slope;
  double intercept;
  double range[2];
  int oriented;
  double directions[9];
  double origin[3];
};

void sendVolume(int fd, const Volume& v) {
  WireVolume w{};
  w.dims = v.dims;
  for (int a = 0; a < 3; ++a) {
    w.spacing[a] = v.spacing[a];
    w.origin[a] = v.origin[a];
    for (int b = 0; b < 3; ++b) {
      w.directions[a * 3 + b] = v.directions[a][b];
    }
  }
  w.type = static_cast<int>(v.type);
  w.slope = v.slope;
  w.intercept = v.intercept;
  w.range[0] = v.range[0];
  w.range[1] = v.range[1];
  w.oriented = v.oriented ? 1 : 0;
  writeAll(fd, &w, sizeof w);
  writeString(fd, v.source);
  writeString(fd, v.modality);
  writeString(fd, v.orientation);
  const std::uint64_t warnings = v.warnings.size();
  writeAll(fd, &warnings, sizeof warnings);
  for (const auto& s : v.warnings) {
    writeString(fd, s);
  }
  const std::uint64_t n = v.data.size();
  writeAll(fd, &n, sizeof n);
  writeAll(fd, v.data.data(), v.data.size());
}

bool receiveVolume(int fd, Volume& v) {
  WireVolume w{};
  std::uint64_t warnings = 0;
  if (!readAll(fd, &w, sizeof w) || !readString(fd, v.source, 1u << 20) ||
      !readString(fd, v.modality, 1u << 20) || !readString(fd, v.orientation, 1u << 20) ||
      !readAll(fd, &warnings, sizeof warnings) || warnings > 100000) {
    return false;
  }
  v.warnings.resize(warnings);
  for (auto& s : v.warnings) {
    if (!readString(fd, s, 1u << 20)) {
      return false;
    }
  }
  std::uint64_t n = 0;
  if (!readAll(fd, &n, sizeof n) || n > kMaxVolumeBytes) {
    return false;
  }
  v.dims = w.dims;
  for (int a = 0; a < 3; ++a) {
    v.spacing[a] = w.spacing[a];
    v.origin[a] = w.origin[a];
    for (int b = 0; b < 3; ++b) {
      v.directions[a][b] = w.directions[a * 3 + b];
    }
  }
  v.type = static_cast<VoxelType>(w.type);
  v.slope = w.slope;
  v.intercept = w.intercept;
  v.range = {w.range[0], w.range[1]};
  v.oriented = w.oriented != 0;
  v.data.resize(n);
  return readAll(fd, v.data.data(), n);
}

}  // namespace

bool sendFailure(int fd, const std::function<void()>& read, const std::string& outOfMemory) {
  char status = 0;
  std::string error;
  try {
    read();
  } catch (const std::bad_alloc&) {
    status = 1;
    error = outOfMemory;
  } catch (const std::exception& e) {
    status = 1;
    error = e.what();
  }
  writeAll(fd, &status, 1);
  if (status != 0) {
    writeString(fd, error);
  }
  return status != 0;
}

void sendVolumeResult(int fd, const std::string& path, const std::function<Volume()>& read) {
  Volume v;
  if (!sendFailure(
          fd, [&] { v = read(); }, path + ": out of memory reading it")) {
    sendVolume(fd, v);
  }
}

int readerHelperMain(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.size() >= 3 && args[0] == "dicom") {
    const auto from = static_cast<std::size_t>(std::strtoull(args[1].c_str(), nullptr, 10));
    sendDicomSlices(STDOUT_FILENO, std::vector<std::string>(args.begin() + 2, args.end()), from);
    return 0;
  }
  if (args.size() == 2 && args[0] == "vdb") {
    sendVolumeResult(STDOUT_FILENO, args[1], [&] { return readOpenVdbInProcess(args[1]); });
    return 0;
  }
  std::fputs(
      "usage: tfs-reader dicom FROM FILE... | tfs-reader vdb FILE (TF Studio's isolated "
      "reader; it writes to a pipe)\n",
      stderr);
  return 2;
}

Volume readVolumeIsolated(const std::string& path, const char* library,
                          const std::vector<std::string>& helperArgs,
                          const std::function<Volume()>& read, LoadControl* control) {
  ChildProcess child(helperArgs, [&](int fd) { sendVolumeResult(fd, path, read); });
  reportProgress(control, 0.1);
  char status = 0;
  Volume v;
  std::string error;
  bool ok = readAll(child.fd(), &status, 1);
  if (ok) {
    ok = status != 0 ? readString(child.fd(), error, 1u << 20) : receiveVolume(child.fd(), v);
  }
  if (!ok) {
    const std::string fate = child.finish();
    throw InputError(path + ": " + library + " failed reading it (" +
                     (fate.empty() ? std::string("no result") : fate) +
                     "); the file is corrupt or uses an encoding it cannot decode");
  }
  child.finish();
  if (status != 0) {
    throw InputError(error);
  }
  reportProgress(control, 1.0);
  return v;
}

}  // namespace tfs::detail
