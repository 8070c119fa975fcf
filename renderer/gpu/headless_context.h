// A windowless OpenGL 4.5 core context from EGL, for batch renders and GL tests.
#pragma once

#include <string>

namespace tfs {

/// Creates and makes current an OpenGL 4.5 core context without a window. Tries a hardware EGL
/// device first (EGL_EXT_platform_device, skipping software devices), then Mesa's surfaceless
/// platform (llvmpipe). Throws GlUnavailableError saying what was tried and why each failed.
class HeadlessContext {
 public:
  HeadlessContext();
  ~HeadlessContext();
  HeadlessContext(const HeadlessContext&) = delete;
  HeadlessContext& operator=(const HeadlessContext&) = delete;

  /// Which EGL platform and device the context came from.
  const std::string& description() const { return description_; }

 private:
  friend class SharedContext;
  void* display_ = nullptr;
  void* context_ = nullptr;
  void* config_ = nullptr;
  std::string description_;
};

/// A second context on the same display that shares objects (textures, buffers) with a
/// HeadlessContext, for a thread that uploads while the first renders. Made current only on the
/// thread that calls makeCurrent(); destroyed before the context it shares.
class SharedContext {
 public:
  explicit SharedContext(const HeadlessContext& share);
  ~SharedContext();
  SharedContext(const SharedContext&) = delete;
  SharedContext& operator=(const SharedContext&) = delete;
  void makeCurrent();
  void release();

 private:
  void* display_ = nullptr;
  void* context_ = nullptr;
  void* config_ = nullptr;
};

/// Facts about the current GL context, for `tfstudio info` and the status bar.
struct GlInfo {
  std::string vendor, renderer, version, glslVersion;
  int max3DTextureSize = 0, maxTextureSize = 0, maxViewportWidth = 0, maxViewportHeight = 0;
  long long maxSsboSize = 0;
};
GlInfo queryGlInfo();

}  // namespace tfs
