// The window's playback of a time series (docs/contract.md §13): a slider over the steps,
// Play/Pause, a rate and loop; steps read ahead and upload on other threads (SeriesPlayer), so a
// frame never waits: until the step asked for is ready, the last one stays and the status says so.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "app/gui_app.h"
#include "renderer/core/system_memory.h"
#include "ui/tf_editor.h"

namespace tfs::app {

void App::seriesAfterLoad(std::shared_ptr<const TimeSeries> series) {
  player_.reset();
  series_ = std::move(series);
  const int wanted = std::exchange(doc_.timeStep, 0);
  play_ = Playback{};
  play_.stepHistogram = doc_.histogram;
  if (!series_) {
    return;
  }
  SeriesPlayer::UploadContext upload;
  if (uploadWindow_ != nullptr) {
    upload = [this](const std::function<void()>& job) {
      const std::lock_guard<std::mutex> lock(uploadMutex_);
      glfwMakeContextCurrent(uploadWindow_);
      job();
      glfwMakeContextCurrent(nullptr);
    };
  }
  player_ = std::make_unique<SeriesPlayer>(
      series_, static_cast<std::size_t>(physicalMemoryBytes() / 4), upload, 512);
  // The loaded step 0 is on show; a scene's volume.time is asked for at once.
  play_.step = std::clamp(wanted, 0, series_->steps() - 1);
  play_.clock = play_.step;
  player_->poll(0);
  if (play_.step != 0) {
    player_->poll(play_.step);
  }
  doc_.timeStep = play_.step;
}

void App::stepPlayback() {
  if (!player_) {
    return;
  }
  const double now = glfwGetTime();
  const double dt = std::clamp(now - play_.lastTime, 0.0, 0.25);
  play_.lastTime = now;
  const int n = series_->steps();
  if (play_.playing) {
    play_.clock += dt * play_.rate;
    if (play_.clock > n - 1 + 0.5) {
      if (play_.loop) {
        play_.clock = std::fmod(play_.clock + 0.5, static_cast<double>(n)) - 0.5;
      } else {
        play_.clock = n - 1;
        play_.playing = false;
      }
    }
    play_.step = std::clamp(static_cast<int>(std::floor(play_.clock + 0.5)), 0, n - 1);
  }
  player_->setGradientRanges(doc_.tf.usesGradient());
  std::optional<PreparedStep> p = player_->poll(play_.step, 1, play_.loop);
  for (const std::string& e : player_->cache().takeErrors()) {
    showError(e);
    play_.playing = false;
  }
  if (!p) {
    return;
  }
  try {
    VolumeTexture old =
        caster_.adoptVolume(*p->volume, std::move(p->texture), std::move(p->blocks));
    GLsync fence = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
    glFlush();
    player_->recycle(std::move(old), fence);
  } catch (const std::exception& e) {
    showError(e.what());
    return;
  }
  // The GUI never edits a volume in place: the cache's copy is shared, not copied.
  doc_.volume = std::const_pointer_cast<Volume>(p->volume);
  doc_.timeStep = p->step;
  if (p->histogram) {
    play_.stepHistogram = std::move(*p->histogram);
    if (!play_.seriesHistogram) {
      doc_.histogram = play_.stepHistogram;
    }
  }
  if (doc_.labels) {
    labelsAfterLoad(false);  // the caster dropped them with the last step
  }
  changes_.force = true;
}

void App::drawTimeControls() {
  if (!series_ || !player_) {
    return;
  }
  const int n = series_->steps();
  ImGui::Separator();
  if (ImGui::Button(play_.playing ? "Pause" : "Play")) {
    play_.playing = !play_.playing;
    play_.clock = play_.step;
    play_.lastTime = glfwGetTime();
  }
  ui::tooltip("Play the series at the rate below; steps are read ahead as it plays");
  ImGui::SameLine();
  int step = play_.step;
  ImGui::SetNextItemWidth(-1);
  if (ImGui::SliderInt("##time", &step, 0, n - 1, "step %d")) {
    play_.step = step;
    play_.clock = step;
  }
  ui::tooltip((series_->kind() + ", " + std::to_string(n) + " steps; the TF's range " +
               series_->rangeNote())
                  .c_str());
  ImGui::SetNextItemWidth(120);
  ImGui::SliderFloat("steps/s", &play_.rate, 0.5f, 60.0f, "%.1f", ImGuiSliderFlags_Logarithmic);
  ImGui::SameLine();
  ImGui::Checkbox("loop", &play_.loop);
  if (ImGui::Checkbox("histogram of the series", &play_.seriesHistogram)) {
    if (play_.seriesHistogram && play_.series.counts.empty()) {
      // Sampled: up to 8 steps evenly spaced, read once (on this thread: a click's wait).
      const int count = std::min(n, 8);
      const auto r = series_->range();
      for (int k = 0; k < count; ++k) {
        const int t =
            count == 1 ? 0 : static_cast<int>(std::lround(double(k) * (n - 1) / (count - 1)));
        try {
          const Histogram h = computeHistogram(series_->step(t), 512, r[0], r[1]);
          if (play_.series.counts.empty()) {
            play_.series = h;
          } else {
            for (std::size_t b = 0; b < h.counts.size(); ++b) {
              play_.series.counts[b] += h.counts[b];
            }
          }
        } catch (const std::exception& e) {
          showError(e.what());
          break;
        }
      }
    }
    doc_.histogram =
        play_.seriesHistogram && !play_.series.counts.empty() ? play_.series : play_.stepHistogram;
  }
  ui::tooltip(
      "The editor's histogram over the whole series (sampled from up to 8 steps), or of "
      "the step on show");
}

std::string App::playbackStatus() const {
  if (!player_) {
    return "";
  }
  const int shown = player_->shown();
  const std::string of = " of " + std::to_string(series_->steps());
  if (shown != play_.step) {
    return "step " + std::to_string(play_.step) + of + " loading; showing step " +
           std::to_string(std::max(shown, 0));
  }
  return "step " + std::to_string(shown) + of + (play_.playing ? " playing" : "");
}

}  // namespace tfs::app
