#include "ui/animation_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "renderer/core/setting_ranges.h"
#include "ui/tf_editor.h"

namespace tfs::ui {

namespace {

ImVec4 lastItemRect() {
  const ImVec2 a = ImGui::GetItemRectMin();
  const ImVec2 b = ImGui::GetItemRectMax();
  return {a.x, a.y, b.x, b.y};
}

/// The keyframes' rows: go to, time, replace, up, down, delete.
void drawKeyframeRows(Animation& animation, AnimationPanelState& state,
                      AnimationPanelActions& act) {
  auto& keys = animation.keyframes;
  int remove = -1;
  int swapUp = -1;
  for (int i = 0; i < static_cast<int>(keys.size()); ++i) {
    const auto k = static_cast<std::size_t>(i);
    ImGui::PushID(i);
    char label[32];
    std::snprintf(label, sizeof label, "%d", i + 1);
    const bool here = std::abs(keys[k].time - state.time) < kMinKeyframeGap;
    if (ImGui::Selectable(label, here, 0, ImVec2(ImGui::GetFontSize() * 1.5f, 0))) {
      state.time = keys[k].time;
      state.playing = false;
      act.showTime = true;
    }
    tooltip("Show this keyframe's view");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 5.0f);
    float t = static_cast<float>(keys[k].time);
    if (ImGui::DragFloat("##time", &t, 0.01f, 0.0f, 1e6f, "%.2f s")) {
      retimeKeyframe(animation, k, t);
      act.edited = true;
      act.showTime = true;
    }
    tooltip("Drag or type to retime (it stays between its neighbours)");
    ImGui::SameLine();
    if (ImGui::SmallButton("Update")) {
      act.replaceKeyframe = i;
    }
    tooltip("This keyframe takes the view as it is now");
    ImGui::SameLine();
    ImGui::BeginDisabled(i == 0);
    if (ImGui::ArrowButton("##up", ImGuiDir_Up)) {
      swapUp = i;
    }
    ImGui::EndDisabled();
    tooltip("Swap this view with the one before (the times stay)");
    ImGui::SameLine();
    ImGui::BeginDisabled(i + 1 == static_cast<int>(keys.size()));
    if (ImGui::ArrowButton("##down", ImGuiDir_Down)) {
      swapUp = i + 1;
    }
    ImGui::EndDisabled();
    tooltip("Swap this view with the one after");
    ImGui::SameLine();
    if (ImGui::SmallButton("x")) {
      remove = i;
    }
    if (i == 0) {
      state.rects.firstDelete = lastItemRect();
    }
    tooltip("Delete this keyframe");
    ImGui::PopID();
  }
  if (swapUp > 0) {
    swapKeyframes(animation, static_cast<std::size_t>(swapUp),
                  static_cast<std::size_t>(swapUp - 1));
    act.edited = true;
    act.showTime = true;
  }
  if (remove >= 0) {
    keys.erase(keys.begin() + remove);
    act.edited = true;
    act.showTime = !keys.empty();
  }
}

void drawTimeline(Animation& animation, AnimationPanelState& state, AnimationPanelActions& act) {
  const double duration = animationDuration(animation);
  float t = static_cast<float>(std::min(state.time, duration));
  ImGui::SetNextItemWidth(-ImGui::GetFontSize() * 3.5f);
  if (ImGui::SliderFloat("##timeline", &t, 0.0f, static_cast<float>(duration), "%.2f s")) {
    state.time = t;
    state.playing = false;
    act.showTime = true;
  }
  state.rects.timeline = lastItemRect();
  tooltip("Scrub: the view shows the interpolated scene at this time");
  ImGui::SameLine();
  if (ImGui::Button(state.playing ? "Pause" : "Play", ImVec2(ImGui::GetFontSize() * 3.2f, 0))) {
    state.playing = !state.playing;
    if (state.playing && state.time >= duration) {
      state.time = 0.0;
    }
    act.showTime = true;
  }
  tooltip("Play in the view in real time (previews where a frame takes longer)");
  const int frames = frameCount(animation);
  const int frame = static_cast<int>(std::lround(state.time * animation.fps));
  ImGui::TextDisabled("frame %d of %d", std::min(frame, frames - 1), frames);
  ImGui::SameLine();
  ImGui::Checkbox("Loop", &state.loop);
}

void drawMovieSettings(Animation& animation, AnimationPanelState& state,
                       AnimationPanelActions& act) {
  float fps = static_cast<float>(animation.fps);
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6.0f);
  if (ImGui::DragFloat("fps", &fps, 0.5f, 1.0f, 240.0f, "%.2f")) {
    animation.fps = std::clamp(static_cast<double>(fps), 1.0, 240.0);
    act.edited = true;
  }
  ImGui::SameLine();
  float orbit = static_cast<float>(animation.orbit);
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6.0f);
  if (ImGui::DragFloat("orbit", &orbit, 1.0f, -3600.0f, 3600.0f, "%.0f deg")) {
    animation.orbit = orbit;
    act.edited = true;
  }
  tooltip(
      "Degrees of azimuth added over the whole movie, on top of the keyframes (360 with "
      "one keyframe: a turntable)");
  float length = static_cast<float>(animation.duration.value_or(0.0));
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6.0f);
  if (ImGui::DragFloat("length", &length, 0.05f, 0.0f, 3600.0f,
                       animation.duration ? "%.2f s" : "auto")) {
    if (length > 0.0f) {
      animation.duration = length;
    } else {
      animation.duration.reset();
    }
    act.edited = true;
  }
  tooltip("The movie's length; auto: until the last keyframe (2 s for one keyframe)");
  int size[2] = {state.exportWidth, state.exportHeight};
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 8.0f);
  if (ImGui::InputInt2("size", size)) {
    state.exportWidth = std::clamp(size[0], 16, static_cast<int>(ranges::kMaxImageSide));
    state.exportHeight = std::clamp(size[1], 16, static_cast<int>(ranges::kMaxImageSide));
  }
  int format = static_cast<int>(state.format);
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 11.0f);
  if (ImGui::Combo("format", &format, kMovieFormatNames, IM_ARRAYSIZE(kMovieFormatNames))) {
    state.format = static_cast<MovieFormat>(format);
  }
  if (state.format == MovieFormat::Mp4 &&
      (state.exportWidth % 2 != 0 || state.exportHeight % 2 != 0)) {
    ImGui::TextColored(ImVec4(1.0f, 0.75f, 0.3f, 1.0f), "H.264 needs an even width and height");
  }
}

}  // namespace

AnimationPanelActions drawAnimationPanel(Animation& animation, AnimationPanelState& state,
                                         const MovieExportView& exporting) {
  AnimationPanelActions act;
  if (ImGui::Button("Add keyframe")) {
    act.addKeyframe = true;
  }
  state.rects.add = lastItemRect();
  tooltip(
      "The view as it is now becomes a keyframe at the time below (replacing one there); "
      "the next keyframe goes 2 s later");
  ImGui::SameLine();
  if (ImGui::Button("Open...")) {
    act.open = true;
  }
  tooltip("Open an animation file (tfstudio.animation)");
  ImGui::SameLine();
  ImGui::BeginDisabled(animation.keyframes.empty());
  if (ImGui::Button("Save...")) {
    act.save = true;
  }
  ImGui::EndDisabled();
  tooltip(
      "Save the keyframes, fps, orbit and size as an animation file (tfstudio movie "
      "--animation renders it)");
  if (animation.keyframes.empty()) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextDisabled(
        "No keyframes. Set up a view and add it; then change the view (camera, "
        "TF, settings), move the time and add another. One keyframe and an "
        "orbit of 360 make a turntable.");
    ImGui::PopTextWrapPos();
    return act;
  }
  ImGui::Separator();
  drawTimeline(animation, state, act);
  ImGui::Separator();
  drawKeyframeRows(animation, state, act);
  if (animation.keyframes.empty()) {
    return act;
  }
  ImGui::Separator();
  drawMovieSettings(animation, state, act);
  if (exporting.running) {
    char text[64];
    std::snprintf(text, sizeof text, "%d / %d frames", exporting.done, exporting.total);
    ImGui::ProgressBar(exporting.total > 0 ? static_cast<float>(exporting.done) /
                                                 static_cast<float>(exporting.total)
                                           : 0.0f,
                       ImVec2(-ImGui::GetFontSize() * 4.5f, 0), text);
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) {
      act.cancelExport = true;
    }
    tooltip("Stop the export; nothing of it is kept");
  } else {
    if (ImGui::Button("Export movie...")) {
      act.exportMovie = true;
    }
    state.rects.exportMovie = lastItemRect();
  }
  if (!exporting.running && !exporting.last.empty()) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextDisabled("%s", exporting.last.c_str());
    ImGui::PopTextWrapPos();
  }
  return act;
}

bool advancePlayback(const Animation& animation, AnimationPanelState& state, double seconds) {
  if (!state.playing || animation.keyframes.empty()) {
    return false;
  }
  const double duration = animationDuration(animation);
  state.time += seconds;
  if (state.time > duration) {
    if (state.loop && duration > 0.0) {
      state.time = std::fmod(state.time, duration);
    } else {
      state.time = duration;
      state.playing = false;
    }
  }
  return true;
}

}  // namespace tfs::ui
