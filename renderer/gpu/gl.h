// Move-only RAII wrappers over GL objects, and GL error checks. Needs a current GL 4.5 context.
#pragma once

#include <epoxy/gl.h>

#include <array>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace tfs::gl {

/// A GL name with its deleter: copy deleted, noexcept move, deleted once when non-zero.
template <typename Traits>
class Handle {
 public:
  Handle() = default;
  explicit Handle(GLuint id) : id_(id) {}
  ~Handle() { reset(); }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& other) noexcept : id_(std::exchange(other.id_, 0)) {}
  Handle& operator=(Handle&& other) noexcept {
    if (this != &other) {
      reset();
      id_ = std::exchange(other.id_, 0);
    }
    return *this;
  }
  GLuint id() const { return id_; }
  explicit operator bool() const { return id_ != 0; }
  void reset() {
    if (id_ != 0) {
      Traits::destroy(id_);
      id_ = 0;
    }
  }

 private:
  GLuint id_ = 0;
};

struct TextureTraits {
  static void destroy(GLuint id) { glDeleteTextures(1, &id); }
};
struct BufferTraits {
  static void destroy(GLuint id) { glDeleteBuffers(1, &id); }
};
struct FramebufferTraits {
  static void destroy(GLuint id) { glDeleteFramebuffers(1, &id); }
};
struct VertexArrayTraits {
  static void destroy(GLuint id) { glDeleteVertexArrays(1, &id); }
};
struct ProgramTraits {
  static void destroy(GLuint id) { glDeleteProgram(id); }
};

struct QueryTraits {
  static void destroy(GLuint id) { glDeleteQueries(1, &id); }
};

using Texture = Handle<TextureTraits>;
using Query = Handle<QueryTraits>;
using Buffer = Handle<BufferTraits>;
using Framebuffer = Handle<FramebufferTraits>;
using VertexArray = Handle<VertexArrayTraits>;
using Program = Handle<ProgramTraits>;

Texture createTexture(GLenum target);
Buffer createBuffer();
Framebuffer createFramebuffer();
VertexArray createVertexArray();
/// A query object of `target` (GL_TIME_ELAPSED, ...), deleted when it goes out of scope, also
/// when a render between its begin and end throws.
Query createQuery(GLenum target);

/// Compiles and links a program from vertex and fragment sources. Throws GlError with the
/// info log, naming `label`.
Program buildProgram(std::string_view label, std::string_view vertexSource,
                     std::string_view fragmentSource);
/// Compiles and links a compute program. Throws GlError with the info log, naming `label`.
Program buildComputeProgram(std::string_view label, std::string_view source);

/// Returns "" when glGetError reports nothing, else the names of all pending errors.
std::string pendingErrors();
/// Throws GlError naming `where` if GL reports an error.
void checkErrors(std::string_view where);

/// Throws InputError naming the limit unless this GL can hold a WxH RGBA32F render target: the
/// viewport, texture and renderbuffer limits, and the driver's own answer for the allocation
/// (a proxy texture). Called before any work, so a size past them is exit 2, not a GL failure.
void checkTargetSize(int width, int height);

/// An RGBA32F colour texture with a framebuffer, for headless rendering and float read-back.
class OffscreenTarget {
 public:
  OffscreenTarget(int width, int height);
  GLuint framebuffer() const { return fbo_.id(); }
  int width() const { return width_; }
  int height() const { return height_; }
  /// Reads the image back as RGBA floats, bottom row first (GL order).
  std::vector<float> readPixels() const;
  /// Reads pixel (x, y) (y upward from the bottom row) as RGBA floats.
  std::array<float, 4> readPixel(int x, int y) const;
  /// Replaces the image with RGBA floats, bottom row first (width * height * 4 values). Throws
  /// GlError on any other count.
  void upload(const std::vector<float>& rgba);

 private:
  int width_;
  int height_;
  Texture color_;
  Framebuffer fbo_;
};

}  // namespace tfs::gl
