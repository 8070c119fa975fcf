// Autosave and crash restore: the GUI writes its working state (volume, TF, settings, camera)
// as a scene file when it changes (debounced, atomically), one file per running instance under
// configDir()/autosave/, and its keyframes, when it has some, as an animation file beside it. A
// clean exit deletes the file; a file whose process is gone is what a crash (or SIGKILL, or a power
// cut) left, and the next start offers to restore it.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace tfs::app {

/// configDir() / "autosave".
std::filesystem::path autosaveDir();
/// This process's autosave file: autosaveDir() / "session-PID.scene.json".
std::filesystem::path autosavePath(long pid);
/// The keyframes' autosave beside the scene autosave `sceneFile`: session-PID.animation.json.
std::filesystem::path autosaveAnimationPath(const std::filesystem::path& sceneFile);

/// What a session that did not close left behind.
struct CrashedSession {
  std::filesystem::path file;
  long pid = 0;
  std::string when;                 ///< the file's time, local, "2026-12-14 23:55"
  std::filesystem::path animation;  ///< its keyframes' autosave; empty when it had none
};
/// The newest autosave whose process no longer runs (none when every one belongs to a running
/// instance).
std::optional<CrashedSession> findCrashedSession();

/// Writes `snapshot` (the state as scene JSON text) to `file` once it has stayed the same for
/// `settle` seconds and differs from what was written last; an empty snapshot (nothing to keep)
/// removes the file instead. Call tick() every frame or so.
class Autosaver {
 public:
  Autosaver(std::filesystem::path file, double settle) : file_(std::move(file)), settle_(settle) {}
  /// Returns true when it wrote (or removed) the file. Throws tfs::Error when the write fails (the
  /// old file is kept; writes are atomic).
  bool tick(double now, const std::string& snapshot);
  /// Deletes the file (a clean exit).
  void remove();
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
  double settle_;
  std::string seen_;      ///< the snapshot last seen
  double seenSince_ = 0;  ///< when it was first seen
  std::string written_;   ///< the snapshot last written
};

}  // namespace tfs::app
