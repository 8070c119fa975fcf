// Headless OpenGL 4.5 core context through EGL: hardware device first, then Mesa's surfaceless
// platform. Every failed attempt is recorded so the final error says what was tried.
#include "renderer/gpu/headless_context.h"

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <string>
#include <vector>

#include "renderer/core/error.h"

namespace tfs {

namespace {

bool hasExtension(const char* list, const char* name) {
  if (list == nullptr) {
    return false;
  }
  const std::string all = std::string(" ") + list + " ";
  return all.find(std::string(" ") + name + " ") != std::string::npos;
}

std::string eglErrorName(EGLint e) {
  switch (e) {
    case EGL_SUCCESS:
      return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED:
      return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
      return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
      return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
      return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
      return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
      return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY:
      return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
      return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER:
      return "EGL_BAD_PARAMETER";
    default:
      return "EGL error " + std::to_string(e);
  }
}

/// Initialises `dpy` and creates a current 4.5 core context on it; returns "" or why it failed.
std::string tryDisplay(EGLDisplay dpy, EGLContext& ctxOut, EGLConfig& configOut) {
  if (dpy == EGL_NO_DISPLAY) {
    return "no display (" + eglErrorName(eglGetError()) + ")";
  }
  EGLint major = 0;
  EGLint minor = 0;
  if (!eglInitialize(dpy, &major, &minor)) {
    return "eglInitialize failed (" + eglErrorName(eglGetError()) + ")";
  }
  const char* ext = eglQueryString(dpy, EGL_EXTENSIONS);
  if (!hasExtension(ext, "EGL_KHR_surfaceless_context")) {
    eglTerminate(dpy);
    return "EGL_KHR_surfaceless_context missing";
  }
  if (!eglBindAPI(EGL_OPENGL_API)) {
    eglTerminate(dpy);
    return "desktop OpenGL API not available (" + eglErrorName(eglGetError()) + ")";
  }
  EGLConfig config = nullptr;
  if (!hasExtension(ext, "EGL_KHR_no_config_context")) {
    const EGLint attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE,
                              EGL_PBUFFER_BIT, EGL_NONE};
    EGLint count = 0;
    if (!eglChooseConfig(dpy, attribs, &config, 1, &count) || count < 1) {
      eglTerminate(dpy);
      return "no EGL config for desktop OpenGL";
    }
  }
  const EGLint ctxAttribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                               4,
                               EGL_CONTEXT_MINOR_VERSION,
                               5,
                               EGL_CONTEXT_OPENGL_PROFILE_MASK,
                               EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                               EGL_NONE};
  configOut = config;
  EGLContext ctx = eglCreateContext(dpy, config, EGL_NO_CONTEXT, ctxAttribs);
  if (ctx == EGL_NO_CONTEXT) {
    const std::string why = eglErrorName(eglGetError());
    eglTerminate(dpy);
    return "no OpenGL 4.5 core context (" + why + ")";
  }
  if (!eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx)) {
    const std::string why = eglErrorName(eglGetError());
    eglDestroyContext(dpy, ctx);
    eglTerminate(dpy);
    return "eglMakeCurrent failed (" + why + ")";
  }
  if (epoxy_gl_version() < 45) {
    eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(dpy, ctx);
    eglTerminate(dpy);
    return "context is OpenGL " + std::to_string(epoxy_gl_version() / 10) + "." +
           std::to_string(epoxy_gl_version() % 10) + ", 4.5 needed";
  }
  ctxOut = ctx;
  return "";
}

}  // namespace

HeadlessContext::HeadlessContext() {
  std::vector<std::string> tried;
  const char* clientExt = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (clientExt == nullptr) {
    throw GlUnavailableError(
        "no usable OpenGL 4.5: EGL client extensions cannot be queried (is "
        "libEGL installed?)");
  }
  const bool platformBase = hasExtension(clientExt, "EGL_EXT_platform_base");

  if (platformBase && hasExtension(clientExt, "EGL_EXT_platform_device") &&
      hasExtension(clientExt, "EGL_EXT_device_enumeration")) {
    EGLint count = 0;
    eglQueryDevicesEXT(0, nullptr, &count);
    std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count > 0 ? count : 0));
    if (count > 0) {
      eglQueryDevicesEXT(count, devices.data(), &count);
    }
    for (EGLint i = 0; i < count; ++i) {
      const char* devExt =
          eglQueryDeviceStringEXT(devices[static_cast<std::size_t>(i)], EGL_EXTENSIONS);
      const std::string label = "EGL device " + std::to_string(i);
      if (hasExtension(devExt, "EGL_MESA_device_software")) {
        tried.emplace_back(label + ": skipped (software device; surfaceless is tried next)");
        continue;
      }
      EGLDisplay dpy = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT,
                                                devices[static_cast<std::size_t>(i)], nullptr);
      EGLContext ctx = EGL_NO_CONTEXT;
      EGLConfig config = nullptr;
      const std::string why = tryDisplay(dpy, ctx, config);
      if (why.empty()) {
        display_ = dpy;
        context_ = ctx;
        std::string name;
        if (hasExtension(devExt, "EGL_EXT_device_drm")) {
          const char* drm = eglQueryDeviceStringEXT(devices[static_cast<std::size_t>(i)],
                                                    EGL_DRM_DEVICE_FILE_EXT);
          name = drm ? std::string(" (") + drm + ")" : "";
        }
        description_ = "EGL_EXT_platform_device, " + label + name;
        return;
      }
      tried.emplace_back(label + ": " + why);
    }
    if (count == 0) {
      tried.emplace_back("EGL_EXT_platform_device: no devices");
    }
  } else {
    tried.emplace_back("EGL_EXT_platform_device: not supported by this libEGL");
  }

  if (platformBase && hasExtension(clientExt, "EGL_MESA_platform_surfaceless")) {
    EGLDisplay dpy =
        eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    EGLContext ctx = EGL_NO_CONTEXT;
    EGLConfig config = nullptr;
    const std::string why = tryDisplay(dpy, ctx, config);
    if (why.empty()) {
      display_ = dpy;
      context_ = ctx;
      config_ = config;
      description_ = "EGL_MESA_platform_surfaceless";
      return;
    }
    tried.emplace_back("EGL_MESA_platform_surfaceless: " + why);
  } else {
    tried.emplace_back("EGL_MESA_platform_surfaceless: not supported by this libEGL");
  }

  std::string msg = "no usable OpenGL 4.5 core context; tried:";
  for (const auto& t : tried) {
    msg += "\n  - " + t;
  }
  throw GlUnavailableError(msg);
}

HeadlessContext::~HeadlessContext() {
  auto dpy = static_cast<EGLDisplay>(display_);
  if (dpy != nullptr) {
    eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(dpy, static_cast<EGLContext>(context_));
    eglTerminate(dpy);
  }
}

GlInfo queryGlInfo() {
  GlInfo info;
  auto str = [](GLenum e) {
    const auto* s = reinterpret_cast<const char*>(glGetString(e));
    return s ? std::string(s) : std::string("?");
  };
  info.vendor = str(GL_VENDOR);
  info.renderer = str(GL_RENDERER);
  info.version = str(GL_VERSION);
  info.glslVersion = str(GL_SHADING_LANGUAGE_VERSION);
  glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &info.max3DTextureSize);
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &info.maxTextureSize);
  GLint vp[2] = {0, 0};
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, vp);
  info.maxViewportWidth = vp[0];
  info.maxViewportHeight = vp[1];
  GLint64 ssbo = 0;
  glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &ssbo);
  info.maxSsboSize = ssbo;
  return info;
}

SharedContext::SharedContext(const HeadlessContext& share)
    : display_(share.display_), config_(share.config_) {
  const EGLint ctxAttribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                               4,
                               EGL_CONTEXT_MINOR_VERSION,
                               5,
                               EGL_CONTEXT_OPENGL_PROFILE_MASK,
                               EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                               EGL_NONE};
  context_ = eglCreateContext(static_cast<EGLDisplay>(display_), static_cast<EGLConfig>(config_),
                              static_cast<EGLContext>(share.context_), ctxAttribs);
  if (context_ == EGL_NO_CONTEXT) {
    throw GlUnavailableError("no second OpenGL context sharing the first (" +
                             eglErrorName(eglGetError()) + ")");
  }
}

SharedContext::~SharedContext() {
  eglDestroyContext(static_cast<EGLDisplay>(display_), static_cast<EGLContext>(context_));
}

void SharedContext::makeCurrent() {
  if (!eglMakeCurrent(static_cast<EGLDisplay>(display_), EGL_NO_SURFACE, EGL_NO_SURFACE,
                      static_cast<EGLContext>(context_))) {
    throw GlUnavailableError("eglMakeCurrent of the shared context failed (" +
                             eglErrorName(eglGetError()) + ")");
  }
}

void SharedContext::release() {
  eglMakeCurrent(static_cast<EGLDisplay>(display_), EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
}

}  // namespace tfs
