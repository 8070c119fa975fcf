// The Movie tab (docs/contract.md §8): keyframes taken from the view, the time slider and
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

void App::showAnimationTime() {
  if (keyframes_.showTime(doc_)) {
    // The editor's selection may name a point that the blend does not have.
    editor_.kind = ui::Selection::None;
    editor_.index = -1;
    editor2D_.selected = -1;
  }
}

void App::addViewKeyframe(int replace) {
  try {
    say(keyframes_.addView(doc_, replace));
  } catch (const std::exception& e) {
    showError(e.what());
  }
}

void App::drawAnimationTab() {
  const ui::AnimationPanelActions act =
      ui::drawAnimationPanel(keyframes_.animation, keyframes_.panel, movieExport_.view());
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
    dialogs_.purpose = Dialogs::Purpose::OpenAnimation;
    dialogs_.dialog.open("Open animation", ui::FileDialog::Mode::Open,
                         dialogFolder("animation", sceneFolder()), {".json"});
  }
  if (act.save) {
    dialogs_.purpose = Dialogs::Purpose::SaveAnimation;
    dialogs_.dialog.open("Save animation", ui::FileDialog::Mode::Save,
                         dialogFolder("animation", sceneFolder()), {".json"},
                         "movie.animation.json");
  }
  if (act.exportMovie) {
    const bool mp4 = keyframes_.panel.format == ui::MovieFormat::Mp4;
    dialogs_.purpose = Dialogs::Purpose::ExportMovie;
    dialogs_.dialog.open("Export movie", ui::FileDialog::Mode::Save,
                         dialogFolder("movie", sceneFolder()),
                         {mp4                                                       ? ".mp4"
                          : keyframes_.panel.format == ui::MovieFormat::PngSequence ? ".png"
                                                                                    : ".exr"},
                         mp4 ? "movie.mp4" : "frame");
  }
  if (act.cancelExport) {
    movieExport_.cancel();
  }
}

void App::stepAnimation() {
  if (ui::advancePlayback(keyframes_.animation, keyframes_.panel, ImGui::GetIO().DeltaTime)) {
    showAnimationTime();
  }
  if (movieExport_.finished()) {
    say(movieExport_.view().last, 6.0);
    std::cout << notices_.message << std::endl;  // at once: a script may be waiting on it
    if (movieExport_.view().failed && !options_.screenshot.empty()) {
      std::cerr << "error: " << notices_.message << "\n";
      exitCode_ = 1;
    }
  }
  if (keyframes_.showOnLoad && doc_.volume && !loading_.active()) {
    keyframes_.showOnLoad = false;
    showAnimationTime();
  }
  if (!keyframes_.pendingExport.empty() && doc_.volume && !loading_.active()) {
    const std::string path = keyframes_.pendingExport;
    keyframes_.pendingExport.clear();
    startMovieExport(path);
  }
}

void App::restoreKeyframes(const fs::path& file) {
  std::error_code ec;
  try {
    keyframes_.take(loadAnimation(file.string()));
    fs::remove(file, ec);  // restored: this session's autosave takes over
  } catch (const std::exception& e) {
    fs::rename(file, file.string() + ".bad", ec);
    std::cerr << "warning: the keyframes are not restored: " << e.what() << "\n";
    notices_.configNote = std::string("the keyframes are not restored: ") + e.what() +
                          "; moved aside to " + file.string() + ".bad";
  }
}

void App::openAnimation(const std::string& path) {
  try {
    keyframes_.take(loadAnimation(path));
    const Keyframe& first = keyframes_.animation.keyframes.front();
    if (!doc_.volume || keyframeVolumePath(doc_.volumeSpec) != first.scene.volume.path) {
      // The keyframes' volume first; the view at the panel's time once it has landed.
      startLoad(first.scene.volume.path, first.scene.volume.raw, first.scene.volume.spacing);
      session_.pendingScene = first.scene;
      session_.pendingSceneSpec = first.scene.volume.path;
      keyframes_.showOnLoad = true;
    } else {
      showAnimationTime();
    }
  } catch (const std::exception& e) {
    showError(e.what());  // the keyframes on show stay
  }
}

void App::onAnimationDialogChosen(const std::string& chosen) {
  if (dialogs_.purpose == Dialogs::Purpose::OpenAnimation) {
    openAnimation(chosen);
  } else if (dialogs_.purpose == Dialogs::Purpose::ExportMovie) {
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
  saveAnimation(keyframes_.saved(), path);
  say("saved " + path);
}

void App::startMovieExport(const std::string& chosen) {
  try {
    if (movieExport_.running()) {
      throw InputError("a movie is being exported: wait for it or cancel it");
    }
    if (!doc_.volume || keyframes_.animation.keyframes.empty()) {
      throw InputError("no keyframes: add the view as a keyframe first");
    }
    keyframes_.complete(doc_);
    MovieJob job;
    job.animation = keyframes_.animation;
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
    job.width = keyframes_.panel.exportWidth;
    job.height = keyframes_.panel.exportHeight;
    job.output = movieOutputFor(
        chosen, keyframes_.panel.format == ui::MovieFormat::ExrSequence ? ".exr" : ".png");
    checkMovieOutput(job);
    // The tab shows what is written (--export-movie and the dialog's name choose it too).
    keyframes_.panel.format = isMp4Path(job.output) ? ui::MovieFormat::Mp4
                              : fs::path(job.output).extension() == ".exr"
                                  ? ui::MovieFormat::ExrSequence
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
