// GL object creation, program building with info logs, error checks, the offscreen float target.
#include "renderer/gpu/gl.h"

#include <cstdio>
#include <initializer_list>
#include <string>

#include "renderer/core/error.h"

namespace tfs::gl {

namespace {
/// A GL enum as GL documents it: 0x0506.
std::string hex(GLenum value) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%04X", static_cast<unsigned>(value));
  return text;
}
}  // namespace

Texture createTexture(GLenum target) {
  GLuint id = 0;
  glCreateTextures(target, 1, &id);
  return Texture(id);
}

Buffer createBuffer() {
  GLuint id = 0;
  glCreateBuffers(1, &id);
  return Buffer(id);
}

Framebuffer createFramebuffer() {
  GLuint id = 0;
  glCreateFramebuffers(1, &id);
  return Framebuffer(id);
}

VertexArray createVertexArray() {
  GLuint id = 0;
  glCreateVertexArrays(1, &id);
  return VertexArray(id);
}

namespace {
struct ShaderGuard {
  GLuint id;
  ~ShaderGuard() { glDeleteShader(id); }
};

GLuint compile(std::string_view label, GLenum stage, std::string_view source) {
  const GLuint shader = glCreateShader(stage);
  const char* text = source.data();
  const auto length = static_cast<GLint>(source.size());
  glShaderSource(shader, 1, &text, &length);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint len = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &len);
    std::string log(static_cast<std::size_t>(len > 0 ? len : 1), '\0');
    glGetShaderInfoLog(shader, len, nullptr, log.data());
    glDeleteShader(shader);
    throw GlError(std::string(label) + (stage == GL_VERTEX_SHADER ? " (vertex)" : " (fragment)") +
                  ": shader compile failed:\n" + log);
  }
  return shader;
}
}  // namespace

namespace {
// Links the compiled shaders into a program; throws GlError with the log, naming `label`.
Program link(std::string_view label, std::initializer_list<GLuint> shaders) {
  Program program(glCreateProgram());
  for (const GLuint s : shaders) {
    glAttachShader(program.id(), s);
  }
  glLinkProgram(program.id());
  GLint ok = GL_FALSE;
  glGetProgramiv(program.id(), GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint len = 0;
    glGetProgramiv(program.id(), GL_INFO_LOG_LENGTH, &len);
    std::string log(static_cast<std::size_t>(len > 0 ? len : 1), '\0');
    glGetProgramInfoLog(program.id(), len, nullptr, log.data());
    throw GlError(std::string(label) + ": program link failed:\n" + log);
  }
  for (const GLuint s : shaders) {
    glDetachShader(program.id(), s);
  }
  return program;
}
}  // namespace

Program buildProgram(std::string_view label, std::string_view vertexSource,
                     std::string_view fragmentSource) {
  const ShaderGuard vs{compile(label, GL_VERTEX_SHADER, vertexSource)};
  const ShaderGuard fs{compile(label, GL_FRAGMENT_SHADER, fragmentSource)};
  return link(label, {vs.id, fs.id});
}

Program buildComputeProgram(std::string_view label, std::string_view source) {
  const ShaderGuard cs{compile(label, GL_COMPUTE_SHADER, source)};
  return link(label, {cs.id});
}

std::string pendingErrors() {
  std::string out;
  for (int guard = 0; guard < 16; ++guard) {
    const GLenum e = glGetError();
    if (e == GL_NO_ERROR) {
      break;
    }
    if (!out.empty()) {
      out += ", ";
    }
    switch (e) {
      case GL_INVALID_ENUM:
        out += "GL_INVALID_ENUM";
        break;
      case GL_INVALID_VALUE:
        out += "GL_INVALID_VALUE";
        break;
      case GL_INVALID_OPERATION:
        out += "GL_INVALID_OPERATION";
        break;
      case GL_INVALID_FRAMEBUFFER_OPERATION:
        out += "GL_INVALID_FRAMEBUFFER_OPERATION";
        break;
      case GL_OUT_OF_MEMORY:
        out += "GL_OUT_OF_MEMORY";
        break;
      default:
        out += "GL error " + hex(e);
    }
  }
  return out;
}

void checkErrors(std::string_view where) {
  const std::string e = pendingErrors();
  if (!e.empty()) {
    throw GlError(std::string(where) + ": " + e);
  }
}

Query createQuery(GLenum target) {
  GLuint id = 0;
  glCreateQueries(target, 1, &id);
  return Query(id);
}

void checkTargetSize(int width, int height) {
  GLint viewport[2] = {0, 0};
  GLint texture = 0;
  GLint renderbuffer = 0;
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, viewport);
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &texture);
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &renderbuffer);
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  const std::pair<const char*, int> limits[] = {
      {"GL_MAX_VIEWPORT_DIMS", std::min(viewport[0], viewport[1])},
      {"GL_MAX_TEXTURE_SIZE", texture},
      {"GL_MAX_RENDERBUFFER_SIZE", renderbuffer}};
  for (const auto& [name, limit] : limits) {
    if (limit > 0 && (width > limit || height > limit)) {
      throw InputError("--size " + size + ": this OpenGL renders at most " + std::to_string(limit) +
                       " pixels a side (" + name + ")");
    }
  }
  glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA32F, width, height, 0, GL_RGBA, GL_FLOAT, nullptr);
  GLint got = 0;
  glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &got);
  pendingErrors();
  if (got == 0) {
    throw InputError("--size " + size + ": this OpenGL cannot allocate a " + size +
                     " float image (" +
                     std::to_string(static_cast<long long>(width) * height * 16 / 1048576) +
                     " MiB; the driver refused it); a smaller --size fits");
  }
}

OffscreenTarget::OffscreenTarget(int width, int height)
    : width_(width),
      height_(height),
      color_(createTexture(GL_TEXTURE_2D)),
      fbo_(createFramebuffer()) {
  glTextureStorage2D(color_.id(), 1, GL_RGBA32F, width, height);
  glNamedFramebufferTexture(fbo_.id(), GL_COLOR_ATTACHMENT0, color_.id(), 0);
  const GLenum status = glCheckNamedFramebufferStatus(fbo_.id(), GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw GlError("offscreen framebuffer " + std::to_string(width) + "x" + std::to_string(height) +
                  " is incomplete (status " + hex(status) + ")");
  }
  checkErrors("OffscreenTarget");
}

std::vector<float> OffscreenTarget::readPixels() const {
  std::vector<float> pixels(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) *
                            4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_.id());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_FLOAT, pixels.data());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  checkErrors("OffscreenTarget::readPixels");
  return pixels;
}

std::array<float, 4> OffscreenTarget::readPixel(int x, int y) const {
  std::array<float, 4> px{0.0f, 0.0f, 0.0f, 0.0f};
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_.id());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(x, y, 1, 1, GL_RGBA, GL_FLOAT, px.data());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  checkErrors("OffscreenTarget::readPixel");
  return px;
}

void OffscreenTarget::upload(const std::vector<float>& rgba) {
  const std::size_t expected =
      static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) * 4;
  if (rgba.size() != expected) {
    throw GlError("OffscreenTarget::upload: " + std::to_string(rgba.size()) + " floats for a " +
                  std::to_string(width_) + "x" + std::to_string(height_) + " RGBA image (" +
                  std::to_string(expected) + " expected)");
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTextureSubImage2D(color_.id(), 0, 0, 0, width_, height_, GL_RGBA, GL_FLOAT, rgba.data());
}

}  // namespace tfs::gl
