// The Animation tab (docs/contract.md §8): keyframes taken from the view, the time slider and
// playback that show the interpolated scene in the view, animation files, and Export movie on a
// thread of its own (app/movie_export.h).
#include <epoxy/gl.h>
// epoxy before GLFW
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <filesystem>
#include <iostream>

#include "app/gui_app.h"
#include "renderer/core/error.h"
#include "renderer/image/movie_file.h"

namespace tfs::app {
namespace fs = std::filesystem;

namespace {

/// The volume as keyframes name it: a path that loads from anywhere (synthetic specs as they are).
std::string keyframeVolumePath(const std::string& spec) {
  if (spec.rfind("synthetic:", 0) == 0 || spec.empty()) {
    return spec;
  }
  std::error_code ec;
  return fs::absolute(spec, ec).lexically_normal().string();
}

}  // namespace

Keyframe App::viewKeyframe(double time) const {
  Keyframe k;
  k.time = time;
  k.scene = doc_.toScene("", animPanel_.exportWidth, animPanel_.exportHeight);
  k.scene.volume.path = keyframeVolumePath(doc_.volumeSpec);
  if (k.scene.volume.labels) {
    k.scene.volume.labels->path = keyframeVolumePath(doc_.labelsSpec);
  }
  return k;
}

void App::completeKeyframes() {
  if (!doc_.volume) {
    return;
  }
  for (Keyframe& k : animation_.keyframes) {
    if (!k.scene.tf) {
      k.scene.tf = TransferFunction::defaultRamp(doc_.volume->range[0], doc_.volume->range[1]);
    }
  }
}

void App::showAnimationTime() {
  if (animation_.keyframes.empty() || !doc_.volume) {
    return;
  }
  completeKeyframes();
  const Scene s =
      sceneAt(animation_, animPanel_.time, doc_.volume->range[0], doc_.volume->range[1]);
  if (!s.tf->sameContent(doc_.tf)) {
    doc_.tf = *s.tf;
    doc_.tf.markChanged();
    doc_.tfIsDefault = false;
    // The editor's selection may name a point that the blend does not have.
    editor_.kind = ui::Selection::None;
    editor_.index = -1;
    editor2D_.selected = -1;
  }
  doc_.settings = s.settings;
  doc_.camera = s.camera;
}

void App::addViewKeyframe(int replace) {
  if (!doc_.volume) {
    showError("Open a volume first: a keyframe is a view of it");
    return;
  }
  const std::string volume = keyframeVolumePath(doc_.volumeSpec);
  if (!animation_.keyframes.empty() && animation_.keyframes.front().scene.volume.path != volume) {
    showError("The keyframes show " + animation_.keyframes.front().scene.volume.path +
              ", and a movie shows one volume: delete them to animate " + volume);
    return;
  }
  if (replace >= 0 && replace < static_cast<int>(animation_.keyframes.size())) {
    const auto i = static_cast<std::size_t>(replace);
    animation_.keyframes[i] = viewKeyframe(animation_.keyframes[i].time);
    animPanel_.time = animation_.keyframes[i].time;
    return;
  }
  const std::size_t i = insertKeyframe(animation_, viewKeyframe(animPanel_.time));
  // The next one goes a segment later, so that "add, change the view, add" makes a movie.
  if (i + 1 == animation_.keyframes.size()) {
    animPanel_.time = animation_.keyframes[i].time + kSecondsPerSegment;
  }
  message_ = "keyframe " + std::to_string(i + 1) + " at " +
             std::to_string(animation_.keyframes[i].time).substr(0, 4) + " s";
  messageUntil_ = glfwGetTime() + 3.0;
}

void App::drawAnimationTab() {
  const ui::AnimationPanelActions act =
      ui::drawAnimationPanel(animation_, animPanel_, movieExport_.view());
  if (act.addKeyframe) {
    addViewKeyframe(-1);
  }
  if (act.replaceKeyframe >= 0) {
    addViewKeyframe(act.replaceKeyframe);
  }
  if (act.showTime) {
    showAnimationTime();
  }
  if (act.open) {
    dialogPurpose_ = DialogPurpose::OpenAnimation;
    dialog_.open("Open animation", ui::FileDialog::Mode::Open,
                 dialogFolder("animation", sceneFolder()), {".json"});
  }
  if (act.save) {
    dialogPurpose_ = DialogPurpose::SaveAnimation;
    dialog_.open("Save animation", ui::FileDialog::Mode::Save,
                 dialogFolder("animation", sceneFolder()), {".json"}, "movie.animation.json");
  }
  if (act.exportMovie) {
    const bool mp4 = animPanel_.format == ui::MovieFormat::Mp4;
    dialogPurpose_ = DialogPurpose::ExportMovie;
    dialog_.open("Export movie", ui::FileDialog::Mode::Save, dialogFolder("movie", sceneFolder()),
                 {mp4                                                 ? ".mp4"
                  : animPanel_.format == ui::MovieFormat::PngSequence ? ".png"
                                                                      : ".exr"},
                 mp4 ? "movie.mp4" : "frame");
  }
  if (act.cancelExport) {
    movieExport_.cancel();
  }
}

void App::stepAnimation() {
  if (ui::advancePlayback(animation_, animPanel_, ImGui::GetIO().DeltaTime)) {
    showAnimationTime();
  }
  if (movieExport_.finished()) {
    message_ = movieExport_.view().last;
    messageUntil_ = glfwGetTime() + 6.0;
    std::cout << message_ << std::endl;  // at once: a script may be waiting on it
    if (movieExport_.view().failed && !options_.screenshot.empty()) {
      std::cerr << "error: " << message_ << "\n";
      exitCode_ = 1;
    }
  }
  if (showAnimationOnLoad_ && doc_.volume && !loading_.active()) {
    showAnimationOnLoad_ = false;
    showAnimationTime();
  }
  if (!pendingExport_.empty() && doc_.volume && !loading_.active()) {
    const std::string path = pendingExport_;
    pendingExport_.clear();
    startMovieExport(path);
  }
}

void App::takeKeyframes(Animation anim) {
  for (Keyframe& k : anim.keyframes) {
    k.scene.volume.path = keyframeVolumePath(k.scene.volume.path);
  }
  if (anim.size) {
    animPanel_.exportWidth = (*anim.size)[0];
    animPanel_.exportHeight = (*anim.size)[1];
  }
  animation_ = std::move(anim);
  animPanel_.playing = false;
}

void App::restoreKeyframes(const fs::path& file) {
  std::error_code ec;
  try {
    takeKeyframes(loadAnimation(file.string()));
    fs::remove(file, ec);  // restored: this session's autosave takes over
  } catch (const std::exception& e) {
    fs::rename(file, file.string() + ".bad", ec);
    std::cerr << "warning: the keyframes are not restored: " << e.what() << "\n";
    configNote_ = std::string("the keyframes are not restored: ") + e.what() + "; moved aside to " +
                  file.string() + ".bad";
  }
}

void App::openAnimation(const std::string& path) {
  try {
    takeKeyframes(loadAnimation(path));
    const Keyframe& first = animation_.keyframes.front();
    if (!doc_.volume || keyframeVolumePath(doc_.volumeSpec) != first.scene.volume.path) {
      // The keyframes' volume first; the view at the panel's time once it has landed.
      loading_.start(first.scene.volume.path, first.scene.volume.raw);
      pendingScene_ = first.scene;
      pendingSceneSpec_ = first.scene.volume.path;
      showAnimationOnLoad_ = true;
    } else {
      showAnimationTime();
    }
  } catch (const std::exception& e) {
    showError(e.what());  // the keyframes on show stay
  }
}

void App::onAnimationDialogChosen(const std::string& chosen) {
  if (dialogPurpose_ == DialogPurpose::OpenAnimation) {
    openAnimation(chosen);
  } else if (dialogPurpose_ == DialogPurpose::ExportMovie) {
    startMovieExport(chosen);
  } else {
    try {
      const std::string path = fs::path(chosen).extension() == ".json" ? chosen : chosen + ".json";
      saveAnimationTo(path);
    } catch (const std::exception& e) {
      showError(e.what());
    }
  }
}

void App::saveAnimationTo(const std::string& path) {
  Animation anim = animation_;
  anim.size = std::array<int, 2>{animPanel_.exportWidth, animPanel_.exportHeight};
  saveAnimation(anim, path);
  message_ = "saved " + path;
  messageUntil_ = glfwGetTime() + 3.0;
}

void App::startMovieExport(const std::string& chosen) {
  try {
    if (movieExport_.running()) {
      throw InputError("a movie is being exported: wait for it or cancel it");
    }
    if (!doc_.volume || animation_.keyframes.empty()) {
      throw InputError("no keyframes: add the view as a keyframe first");
    }
    completeKeyframes();
    MovieJob job;
    job.animation = animation_;
    job.animation.size.reset();
    checkAnimation(job.animation, "the animation");
    if (const std::string* map = animationLabelMap(job.animation)) {
      // The map is the one on show (the keyframes hold its path, not its ids).
      if (!doc_.labels || keyframeVolumePath(doc_.labelsSpec) != *map) {
        throw InputError(
            "the keyframes' label map " + *map +
            (doc_.labels ? " is not the one on show, " + doc_.labelsSpec : " is not open") +
            ": open it (Labels) to export the movie");
      }
      job.labels = doc_.labels;
    }
    job.range = doc_.volume->range;
    job.volumePath = keyframeVolumePath(doc_.volumeSpec);
    job.width = animPanel_.exportWidth;
    job.height = animPanel_.exportHeight;
    job.output =
        movieOutputFor(chosen, animPanel_.format == ui::MovieFormat::ExrSequence ? ".exr" : ".png");
    checkMovieOutput(job);
    // The tab shows what is written (--export-movie and the dialog's name choose it too).
    animPanel_.format = isMp4Path(job.output)                        ? ui::MovieFormat::Mp4
                        : fs::path(job.output).extension() == ".exr" ? ui::MovieFormat::ExrSequence
                                                                     : ui::MovieFormat::PngSequence;
    movieExport_.start(std::move(job), doc_.volume);
  } catch (const std::exception& e) {
    showError(e.what());
    if (!options_.screenshot.empty() && chosen == options_.exportMovie) {
      // --export-movie from a script: its error is the run's, as the CLI's movie says it.
      std::cerr << "error: " << e.what() << "\n";
      exitCode_ = dynamic_cast<const InputError*>(&e) != nullptr ? 2 : 1;
      glfwSetWindowShouldClose(window_, GLFW_TRUE);
    }
  }
}

}  // namespace tfs::app
