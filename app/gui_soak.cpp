// The soak driver (scripts/soak): with --soak SECONDS the app edits itself at random (TF points
// moved, added and removed, presets applied, undo and redo, switches flipped, the camera moved,
// the compare view toggled, volumes loaded) for that long, counting GL errors each frame, then
// exits with a summary line. What a user does in an afternoon, in minutes.
#include <epoxy/gl.h>
// GLFW after epoxy
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

#include "app/gui_app.h"

namespace tfs::app {

namespace {
/// Volumes the soak loads in turn: synthetic ones of a few sizes and types, and the sample
/// scans when TFS_SAMPLES_DIR has them.
std::vector<std::string> soakVolumes() {
  std::vector<std::string> v = {"synthetic:marschner-lobb:48", "synthetic:sphere:40",
                                "synthetic:constant:24,16,8:0.5", "synthetic:marschner-lobb:64"};
  if (const char* dir = std::getenv("TFS_SAMPLES_DIR"); dir != nullptr) {
    for (const char* name : {"stent.npz", "ch2.nii.gz"}) {
      const std::string path = std::string(dir) + "/" + name;
      if (std::filesystem::exists(path)) {
        v.push_back(path);
      }
    }
  }
  return v;
}
}  // namespace

void App::soakEditTf() {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double r = unit(soakRng_);
  if (r < 0.4 && !tf_.opacity.empty()) {  // drag a point
    auto& p = tf_.opacity[std::uniform_int_distribution<std::size_t>(
        0, tf_.opacity.size() - 1)(soakRng_)];
    p.alpha = std::clamp(p.alpha + (unit(soakRng_) - 0.5) * 0.2, 0.0, 1.0);
  } else if (r < 0.6) {  // add one
    const auto [lo, hi] = pointSpan(tf_);
    OpacityPoint p;
    p.x = lo + unit(soakRng_) * (hi - lo);
    p.alpha = unit(soakRng_);
    tf_.opacity.push_back(p);
    std::sort(tf_.opacity.begin(), tf_.opacity.end(),
              [](const OpacityPoint& a, const OpacityPoint& b) { return a.x < b.x; });
  } else if (r < 0.75 && tf_.opacity.size() > 2) {  // remove one
    tf_.opacity.erase(tf_.opacity.begin() +
                      static_cast<std::ptrdiff_t>(std::uniform_int_distribution<std::size_t>(
                          1, tf_.opacity.size() - 2)(soakRng_)));
  } else if (r < 0.85 && !presets_.empty()) {  // apply a preset
    tf_ = presets_[std::uniform_int_distribution<std::size_t>(0, presets_.size() - 1)(soakRng_)].tf;
  } else if (r < 0.93) {
    editor_.history.undo(tf_);
    tf_.markChanged();
    return;
  } else {
    editor_.history.redo(tf_);
    tf_.markChanged();
    return;
  }
  tf_.markChanged();
  tfIsDefault_ = false;
  editor_.history.commit(tf_);
}

void App::soakStep() {
  if (soakSeconds_ <= 0.0) {
    return;
  }
  const double now = glfwGetTime();
  if (soakStart_ < 0.0) {
    soakStart_ = now;
    soakVolumes_ = soakVolumes();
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
              << " MiB shader variants=" << caster_.variantCount() << " loads=" << soakLoads_
              << "\n"
              << std::flush;
  }
  if (now - soakStart_ > soakSeconds_) {
    std::cout << "soak: " << soakActions_ << " actions, " << soakLoads_ << " loads, " << frameCount_
              << " frames, " << soakGlErrors_ << " GL errors in "
              << static_cast<int>(now - soakStart_) << " s\n";
    exitCode_ = soakGlErrors_ == 0 ? 0 : 1;
    glfwSetWindowShouldClose(window_, GLFW_TRUE);
    return;
  }
  if (loading_.active()) {
    return;
  }
  ++soakActions_;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double r = unit(soakRng_);
  RenderSettings& s = p_.settings;
  if (r < 0.45) {
    soakEditTf();
  } else if (r < 0.7) {  // the camera, as a drag would move it
    p_.camera.azimuth = std::fmod(p_.camera.azimuth + (unit(soakRng_) - 0.5) * 40.0, 360.0);
    p_.camera.elevation =
        std::clamp(p_.camera.elevation + (unit(soakRng_) - 0.5) * 20.0, -89.0, 89.0);
    p_.camera.zoom = std::clamp(p_.camera.zoom * (0.8 + 0.4 * unit(soakRng_)), 0.3, 5.0);
  } else if (r < 0.9) {  // a switch
    switch (std::uniform_int_distribution<int>(0, 8)(soakRng_)) {
      case 0:
        s.compositing = s.compositing == Compositing::FrontToBack ? Compositing::BackToFront
                                                                  : Compositing::FrontToBack;
        break;
      case 1:
        s.associated = !s.associated;
        break;
      case 2:
        s.earlyTermination = !s.earlyTermination;
        break;
      case 3:
        s.opacityCorrection = !s.opacityCorrection;
        break;
      case 4:
        s.shading.enabled = !s.shading.enabled;
        break;
      case 5:
        s.jitter = !s.jitter;
        break;
      case 6:
        s.mode =
            s.mode == RenderMode::Composite ? RenderMode::MaximumIntensity : RenderMode::Composite;
        break;
      case 7:
        s.step = std::clamp(s.step * (0.5 + unit(soakRng_)), 0.25, 2.0);
        break;
      default:
        p_.compare.enabled = !p_.compare.enabled;
        break;
    }
  } else if (r < 0.91 || (now - soakLastLoad_ > 20.0)) {  // another volume
    soakLastLoad_ = now;
    ++soakLoads_;
    loading_.start(soakVolumes_[soakLoads_ % soakVolumes_.size()]);
  }
}

}  // namespace tfs::app
