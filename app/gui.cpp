// The interactive application's entry: makes the GLFW window and the ImGui context, runs the App
// (gui_app.h), and tears both down.
#include "app/gui.h"

#include <epoxy/gl.h>
// GLFW after epoxy: epoxy provides the GL declarations.
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <iostream>

#include "app/gui_app.h"
#include "app/user_folders.h"
#include "renderer/gpu/headless_context.h"
#include "ui/key_bindings.h"
#include "ui/ui_font.h"

namespace tfs::app {
namespace fs = std::filesystem;

namespace {

constexpr const char* kDefaultVolume = "synthetic:marschner-lobb:128";

// Set by the signal handler (lock-free: async-signal-safe), read by the frame loop, which wakes
// at least every 0.25 s.
std::atomic<bool> gCloseRequested{false};
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void onCloseSignal(int /*signal*/) { gCloseRequested.store(true); }

void installCloseHandlers() {
  struct sigaction action {};
  action.sa_handler = onCloseSignal;
  sigemptyset(&action.sa_mask);
  for (const int sig : {SIGTERM, SIGINT, SIGHUP}) {
    sigaction(sig, &action, nullptr);
  }
}

void dropCallback(GLFWwindow* window, int count, const char** paths) {
  auto* app = static_cast<App*>(glfwGetWindowUserPointer(window));
  if (app != nullptr && count > 0) {
    app->onDrop(paths[0]);
  }
}

void keyCallback(GLFWwindow* window, int key, int scancode, int action, int mods) {
  auto* app = static_cast<App*>(glfwGetWindowUserPointer(window));
  if (app == nullptr) {
    ImGui_ImplGlfw_KeyCallback(window, key, scancode, action, mods);
  } else if (action != GLFW_REPEAT) {  // ImGui repeats held keys itself
    const bool modifier = key >= GLFW_KEY_LEFT_SHIFT && key <= GLFW_KEY_RIGHT_SUPER;
    app->queueInput({InputEvent::Kind::Key, key, scancode, action == GLFW_PRESS, mods,
                     glfwGetTime(), modifier});
  }
}

void mouseButtonCallback(GLFWwindow* window, int button, int action, int mods) {
  auto* app = static_cast<App*>(glfwGetWindowUserPointer(window));
  if (app == nullptr) {
    ImGui_ImplGlfw_MouseButtonCallback(window, button, action, mods);
  } else {
    // Where the pointer was when the button changed: the last motion GLFW reported before it
    // (glfwGetCursorPos asks the server, which may be past it), or, before any motion, now.
    glm::dvec2 at(0.0);
    if (const auto p = app->pointerFromEvents()) {
      at = *p;
    } else {
      glfwGetCursorPos(window, &at.x, &at.y);
    }
    app->queueInput({InputEvent::Kind::MouseButton, button, 0, action == GLFW_PRESS, mods,
                     glfwGetTime(), false, 0.0, at.x, at.y});
  }
}

void cursorPosCallback(GLFWwindow* window, double x, double y) {
  if (auto* app = static_cast<App*>(glfwGetWindowUserPointer(window)); app != nullptr) {
    app->notePointer(x, y);
  }
}

}  // namespace

bool closeRequestedBySignal() { return gCloseRequested.load(); }

namespace {
/// Whether a window at (x, y) has its title bar on some monitor: a saved position left of or above
/// the primary monitor is negative and still good; one on a monitor since unplugged is not.
bool positionOnAMonitor(int x, int y) {
  if (x == Persisted::kUnsetPosition || y == Persisted::kUnsetPosition) {
    return false;
  }
  int count = 0;
  GLFWmonitor** monitors = glfwGetMonitors(&count);
  for (int i = 0; i < count; ++i) {
    int mx = 0;
    int my = 0;
    int mw = 0;
    int mh = 0;
    glfwGetMonitorWorkarea(monitors[i], &mx, &my, &mw, &mh);
    if (x + 40 >= mx && x + 40 < mx + mw && y + 10 >= my && y + 10 < my + mh) {
      return true;
    }
  }
  return false;
}
/// What the window starts with: the remembered state (none in screenshot runs without
/// --remember), with --compare and --size over it.
Persisted startupState(const GuiOptions& options) {
  std::string warning;
  Persisted persisted =
      options.screenshot.empty() || options.remember ? loadPersisted(warning) : Persisted{};
  if (!warning.empty()) {
    std::cerr << "warning: " << warning << "\n";
  }
  if (!options.compare.empty()) {
    if (const auto what = parseCompareName(options.compare)) {
      persisted.compare.enabled = true;
      persisted.compare.what = *what;
      persisted.compare.heatmap = options.heatmap;
    }
  }
  if (options.width > 0 && options.height > 0) {
    persisted.windowWidth = options.width;
    persisted.windowHeight = options.height;
  }
  return persisted;
}

/// Dear ImGui's context, style, font (for the display's scale) and backends for `window`.
void setUpImGui(GLFWwindow* window, const GuiOptions& options) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  std::error_code ec;
  fs::create_directories(configDir(), ec);
  static std::string iniPath = (configDir() / "imgui.ini").string();
  io.IniFilename = options.screenshot.empty() ? iniPath.c_str() : nullptr;
  ImGui::StyleColorsDark();
  ImGui::GetStyle().WindowRounding = 0.0f;
  // A switch that has no effect (MIP's unused sections, back-to-front's early termination) is
  // plainly greyed, not just a little dimmer than the live ones.
  ImGui::GetStyle().DisabledAlpha = 0.4f;
  // A modal dialog leaves the view as it is: no haze over the picture behind it (ImGui dims
  // everything behind a modal by default), so what is rendered stays what is judged.
  ImGui::GetStyle().Colors[ImGuiCol_ModalWindowDimBg] = ImVec4(0.0f, 0.0f, 0.0f, 0.0f);
  // A font with the glyphs the UI writes, sized for the display's scale (HiDPI screens).
  float xscale = 1.0f;
  float yscale = 1.0f;
  glfwGetWindowContentScale(window, &xscale, &yscale);
  const float scale = std::clamp(std::max(xscale, yscale), 1.0f, 4.0f);
  if (ui::loadUiFont(io, std::round(14.0f * scale)).empty()) {
    std::cerr << "note: no DejaVu Sans (apt-get install fonts-dejavu-core): the built-in ASCII "
                 "font is used\n";
  }
  ImGui::GetStyle().ScaleAllSizes(scale);
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ui::setFunctionKeyBase(GLFW_KEY_F1);  // the GLFW backend indexes keys by GLFW key codes
  ImGui_ImplOpenGL3_Init("#version 450 core");
}
}  // namespace

int runGui(const GuiOptions& options) {
  glfwSetErrorCallback([](int code, const char* text) {
    std::cerr << "GLFW error " << code << ": " << text << "\n";
  });
  if (!glfwInit()) {
    std::cerr << "error: no display for the GUI (is DISPLAY set?). Render headless instead:\n"
                 "  tfstudio render VOLUME -o image.png [--tf PRESET]\n"
                 "or run the GUI under a virtual display: xvfb-run -a -s \"-screen 0 1280x800x24\" "
                 "tfstudio\n";
    return 3;
  }
  Persisted persisted = startupState(options);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  // The first window (1280 x 800, or the size remembered) fits the screen it opens on: a laptop's
  // 1024 x 640 work area gets a window of that, not one whose bottom is off the screen. A size
  // given with --size is taken as it is.
  if (!(options.width > 0 && options.height > 0)) {
    if (GLFWmonitor* monitor = glfwGetPrimaryMonitor()) {
      int mx = 0;
      int my = 0;
      int mw = 0;
      int mh = 0;
      glfwGetMonitorWorkarea(monitor, &mx, &my, &mw, &mh);
      fitWindowToWorkArea(persisted.windowWidth, persisted.windowHeight, mw, mh);
    }
  }
  GLFWwindow* window = glfwCreateWindow(persisted.windowWidth, persisted.windowHeight, "TF Studio",
                                        nullptr, nullptr);
  if (window == nullptr) {
    std::cerr
        << "error: no usable OpenGL 4.5 core context for a window (GLFW could not create one)\n";
    glfwTerminate();
    return 3;
  }
  if (positionOnAMonitor(persisted.windowX, persisted.windowY)) {
    glfwSetWindowPos(window, persisted.windowX, persisted.windowY);
  }
  // A hidden window whose context shares textures with the main one: volume textures are made on
  // the loading thread with it (llvmpipe takes ~0.5 s to allocate 512^3 voxels). Without it they
  // are made on the UI thread.
  glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
  GLFWwindow* uploadWindow = glfwCreateWindow(16, 16, "TF Studio upload", nullptr, window);
  glfwDefaultWindowHints();
  glfwMakeContextCurrent(window);
  glfwSwapInterval(options.screenshot.empty() ? 1 : 0);

  setUpImGui(window, options);

  int code = 0;
  try {
    const GlInfo info = queryGlInfo();
    installCloseHandlers();
    App app(window, uploadWindow, options, persisted, info.renderer);
    glfwSetWindowUserPointer(window, &app);
    glfwSetDropCallback(window, dropCallback);
    // Keys and mouse buttons go through the app's queue (the backend's own callbacks are called
    // from it, frame by frame).
    glfwSetKeyCallback(window, keyCallback);
    glfwSetMouseButtonCallback(window, mouseButtonCallback);
    glfwSetCursorPosCallback(window, cursorPosCallback);
    std::string volume = options.volume;
    if (volume.empty() && options.scene.empty()) {
      // A synthetic volume is remembered as a file is (its spec is the whole volume).
      const std::string& last = persisted.lastVolume;
      volume = !last.empty() && (last.rfind("synthetic:", 0) == 0 || fs::exists(last))
                   ? last
                   : kDefaultVolume;
    }
    app.initialLoad(volume, options.tf);
    code = app.run();
    glfwSetWindowUserPointer(window, nullptr);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    code = 1;
  }
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  if (uploadWindow != nullptr) {
    glfwDestroyWindow(uploadWindow);
  }
  glfwDestroyWindow(window);
  glfwTerminate();
  return code;
}

}  // namespace tfs::app
