// Reading through a library that may abort: in a child process. Debian builds GDCM and OpenVDB
// with their assertions on, and some corrupt files end in abort() inside them. No check before
// the call can be complete, so such reads run in a forked child that sends its result through a
// pipe; when it dies, the parent reports the file and what the library said, and goes on.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "renderer/formats/volume/volume_loader.h"

namespace tfs::detail {

/// Writes all of `data` to `fd`; in the child, a failed write (the parent is gone) ends it.
void writeAll(int fd, const void* data, std::size_t n);
/// Reads exactly `n` bytes; false at end of stream (the child exited or died).
bool readAll(int fd, void* data, std::size_t n);
void writeString(int fd, const std::string& s);
bool readString(int fd, std::string& s, std::uint64_t limit);

/// A child process whose output comes through a pipe. It runs the reader helper (`tfs-reader
/// ARGS...`, writing to its stdout) in a fresh process: exec'd, so that it inherits no threads and
/// no locks they held (OpenImageIO's and TBB's pools would deadlock a plain fork). Without the
/// helper (not found) it runs `body(fd)` in the forked copy instead. The destructor kills it
/// when it still runs (a cancelled load).
class ChildProcess {
 public:
  ChildProcess(const std::vector<std::string>& helperArgs, const std::function<void(int)>& body);
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  ~ChildProcess();

  /// The pipe's read end.
  int fd() const { return fd_; }
  /// Waits for the child; its fate in words when it did not exit cleanly ("signal 6 (Aborted):
  /// Assertion `...' failed."), "" when it did.
  std::string finish();

 private:
  std::string errorText();  ///< what the child wrote on stderr (its last MiB)
  std::string lastErrorLine();

  pid_t pid_ = -1;
  int fd_ = -1;
  std::FILE* errors_ = nullptr;  ///< the child's stderr
};

/// The reader helper's path: $TFS_READER, else tfs-reader beside this executable, else the build
/// tree's; "" when none exists.
std::string readerHelperPath();

/// The helper's main: `tfs-reader dicom FROM FILE...` (DICOM slices from index FROM) or
/// `tfs-reader vdb FILE`; writes the results to stdout in the pipe format.
int readerHelperMain(int argc, char** argv);

/// Runs `read` in the child and writes its status byte: 0 on success (false returned; the caller
/// sends the result), else 1 and the error message (true returned). std::bad_alloc becomes
/// `outOfMemory`.
bool sendFailure(int fd, const std::function<void()>& read, const std::string& outOfMemory);

/// The child bodies, shared by the helper and the fork fallback.
void sendDicomSlices(int fd, const std::vector<std::string>& files, std::size_t from);
void sendVolumeResult(int fd, const std::string& path, const std::function<Volume()>& read);
Volume readOpenVdbInProcess(const std::string& path);

/// Runs `read` in a child process and returns its volume. An InputError there is rethrown here;
/// a crash becomes InputError "PATH: LIBRARY failed reading it (signal ...: what it said)".
Volume readVolumeIsolated(const std::string& path, const char* library,
                          const std::vector<std::string>& helperArgs,
                          const std::function<Volume()>& read, LoadControl* control);

}  // namespace tfs::detail
