// The ray caster's compiled shader variants, shared by the contexts of one share group: the
// caster takes them on the UI thread, and a loading thread with its own context current may build
// the common ones ahead of need, so that flipping a switch in the GUI does not stall a frame on a
// compile (a quarter of a second a variant on llvmpipe). Thread-safe.
#pragma once

#include <cstdint>
#include <map>
#include <mutex>
#include <span>

#include "renderer/gpu/gl.h"

namespace tfs {

class ProgramCache {
 public:
  /// The program of `key` (shader_variant.h), built now in the current context when no thread
  /// has built it yet. Throws GlError naming the variant's switches when it does not compile.
  GLuint get(std::uint32_t key);
  /// Builds each of `keys` not built yet, in the current context, and finishes, so that the other
  /// contexts of the share group can use them at once. Compiles outside the lock: get() for a key
  /// already built never waits for it.
  void prepare(std::span<const std::uint32_t> keys);
  /// How many variants are built.
  std::size_t size() const;

 private:
  mutable std::mutex mutex_;
  std::map<std::uint32_t, gl::Program> programs_;
};

/// The program of variant `key`, compiled and linked (raycast.frag with the key's defines).
gl::Program buildRaycastProgram(std::uint32_t key);

}  // namespace tfs
