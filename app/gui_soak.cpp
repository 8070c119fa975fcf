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
  if (soakSeconds_ <= 0.0) {
    return;
  }
  const double now = glfwGetTime();
  if (soakStart_ < 0.0) {
    soakStart_ = now;
    soak_.emplace(soakVolumes());
  }
  for (GLenum e = glGetError(); e != GL_NO_ERROR; e = glGetError()) {
    ++soakGlErrors_;
    std::cerr << "soak: GL error 0x" << std::hex << e << std::dec << " at frame " << frameCount_
              << "\n";
  }
  if (now - soakLastReport_ >= 60.0) {
    soakLastReport_ = now;
    std::ifstream status("/proc/self/status");
    std::string line;
    long rss = 0;
    while (std::getline(status, line)) {
      if (line.rfind("VmRSS:", 0) == 0) {
        rss = std::atol(line.c_str() + 6);
      }
    }
    std::cout << "soak: t=" << static_cast<int>(now - soakStart_) << " s rss=" << rss / 1024
              << " MiB shader variants=" << caster_.variantCount() << " loads=" << soak_->loads()
              << "\n"
              << std::flush;
  }
  if (now - soakStart_ > soakSeconds_) {
    std::cout << "soak: " << soak_->actions() << " actions, " << soak_->loads() << " loads, "
              << frameCount_ << " frames, " << soakGlErrors_ << " GL errors in "
              << static_cast<int>(now - soakStart_) << " s\n";
    exitCode_ = soakGlErrors_ == 0 ? 0 : 1;
    glfwSetWindowShouldClose(window_, GLFW_TRUE);
    return;
  }
  if (loading_.active()) {
    return;
  }
  const SoakDriver::Step step =
      soak_->step(now, doc_, p_.compare, editor_.history, presets_.builtIn());
  if (!step.load.empty()) {
    loading_.start(step.load);
  }
}

}  // namespace tfs::app
