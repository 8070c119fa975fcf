// Movies as files: H.264 in MP4 (yuv420p) through FFmpeg's libraries (libavformat, libavcodec,
// libswscale), so that no ffmpeg binary is needed; and image sequences named by a %04d pattern.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace tfs {

/// Whether `path` names an MP4 movie (by its extension, .mp4 or .m4v).
bool isMp4Path(const std::string& path);
/// Throws InputError unless w×h suits H.264 in yuv420p: even sides (4:2:0 halves both), at least
/// 16 pixels; the message says the nearest even size.
void checkMp4Size(const std::string& path, int width, int height);

/// Checks an image-sequence pattern: exactly one %d conversion (%d, %4d or %04d, width at most 9)
/// and no other % but %%. Throws InputError "PATTERN: problem" otherwise.
void checkFramePattern(const std::string& pattern);
/// The pattern with frame k in place of its %d (checkFramePattern holds).
std::string framePath(const std::string& pattern, int k);

/// What a movie named `chosen` in a save dialog is written as: an MP4 or a pattern as it is, else
/// the name numbered ("frame.png" -> "frame-%04d.png"; `extension` where it has none).
std::string movieOutputFor(const std::string& chosen, const std::string& extension);

/// An H.264 MP4 being written. Frames are RGBA floats bottom row first (GL order), clamped to
/// [0, 1] and rounded to 8 bits as PNGs are, alpha dropped; converted to BT.709 limited-range
/// yuv420p. finish() flushes the encoder and writes the index; a writer destroyed before finish()
/// leaves a file that is not a movie, so the caller writes to a temporary name (movie.h).
class Mp4Writer {
 public:
  /// Throws Error naming `path` when the encoder or the file cannot be opened.
  Mp4Writer(const std::string& path, int width, int height, double fps);
  ~Mp4Writer();
  Mp4Writer(const Mp4Writer&) = delete;
  Mp4Writer& operator=(const Mp4Writer&) = delete;

  void write(const std::vector<float>& rgba);
  void finish();
  /// The encoder's name ("libx264").
  std::string encoderName() const;

 private:
  struct State;
  std::unique_ptr<State> s_;
};

}  // namespace tfs
