// The soak (scripts/soak): with --soak SECONDS the soak driver (soak_driver.h) edits the document
// at random for that long while the app counts GL errors each frame, then it exits with a
// summary line.
#include <epoxy/gl.h>
// GLFW after epoxy
#include <GLFW/glfw3.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

#include "app/gui_app.h"

namespace tfs::app {

void App::soakStep() {
  if (hooks_.soak.seconds <= 0.0) {
    return;
  }
  const double now = glfwGetTime();
  if (hooks_.soak.start < 0.0) {
    hooks_.soak.start = now;
    hooks_.soak.driver.emplace(soakVolumes());
  }
  for (GLenum e = glGetError(); e != GL_NO_ERROR; e = glGetError()) {
    ++hooks_.soak.glErrors;
    std::cerr << "soak: GL error 0x" << std::hex << e << std::dec << " at frame " << times_.count
              << "\n";
  }
  if (now - hooks_.soak.lastReport >= 60.0) {
    hooks_.soak.lastReport = now;
    std::ifstream status("/proc/self/status");
    std::string line;
    long rss = 0;
    while (std::getline(status, line)) {
      if (line.rfind("VmRSS:", 0) == 0) {
        rss = std::atol(line.c_str() + 6);
      }
    }
    std::cout << "soak: t=" << static_cast<int>(now - hooks_.soak.start) << " s rss=" << rss / 1024
              << " MiB shader variants=" << caster_.variantCount()
              << " loads=" << hooks_.soak.driver->loads() << "\n"
              << std::flush;
  }
  if (now - hooks_.soak.start > hooks_.soak.seconds) {
    std::cout << "soak: " << hooks_.soak.driver->actions() << " actions, "
              << hooks_.soak.driver->loads() << " loads, " << times_.count << " frames, "
              << hooks_.soak.glErrors << " GL errors in "
              << static_cast<int>(now - hooks_.soak.start) << " s\n";
    exitCode_ = hooks_.soak.glErrors == 0 ? 0 : 1;
    glfwSetWindowShouldClose(window_, GLFW_TRUE);
    return;
  }
  if (loading_.active()) {
    return;
  }
  const SoakDriver::Step step =
      hooks_.soak.driver->step(now, doc_, p_.compare, editor_.history, presets_.builtIn());
  if (!step.load.empty()) {
    startLoad(step.load);
  }
}

}  // namespace tfs::app
