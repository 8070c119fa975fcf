// The one way every output is written (images, scripts, CSV, JSON, presets, scenes, settings).
//
// The rule: a target that does not exist, or is a regular file, is replaced atomically (a
// temporary file in the target's folder, fsync, rename), so a crash never leaves half a file. A
// symlink is followed (to the end of its chain) and the file it names is replaced that way, so the
// link stays a link. A target that exists and is not a regular file (a character or block device
// such as /dev/null or /dev/stdout, a FIFO) is written through: opened without creating or
// truncating, written, closed; it is never renamed over, so a device node is never replaced. A
// FIFO without a reader, a socket and a folder are refused. checkOutput says all this before any
// work is done.
#pragma once

#include <cstddef>
#include <string>

namespace tfs {

struct OutputTarget {
  std::string path;     ///< where the bytes go: the path given, with symlinks followed
  bool stream = false;  ///< a device or FIFO: written through, never renamed over
  std::string tempDir;  ///< where a temporary copy is made (the target's folder, or $TMPDIR)
};

/// Checks that `path` can be written as the rule above says: its folder exists and is writable,
/// it is not a folder or a socket. Throws InputError "PATH: problem". Call it before the work.
OutputTarget checkOutput(const std::string& path);

/// checkOutput for a writer at work: the same checks, thrown as Error (the work is done, so the
/// problem is no longer the user's input but the write).
OutputTarget outputTargetForWriting(const std::string& path);

/// Writes `size` bytes to `path` by the rule above. Throws Error "PATH: cannot write: why".
void writeOutput(const std::string& path, const void* data, std::size_t size);

/// Moves a finished temporary file (written by a library that writes files itself, such as
/// OpenImageIO) into place at `target` by the rule above; the temporary file is gone after.
void placeOutput(const std::string& temporary, const OutputTarget& target);

}  // namespace tfs
