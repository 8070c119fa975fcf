// The ray inspector in the app: Ctrl+click pins a pixel of the view; its ray is probed on the CPU
// whenever the TF, the settings, the camera or the view change (renderer/render/ray_probe.h), the
// GPU's pixel is read back once the full image is done, and the panel (ui/ray_inspector.h) shows
// both. Its picks mark the TF editor and add bumps to the TF (one undo step each).
#include <epoxy/gl.h>
#include <optional>
// GLFW after epoxy: epoxy provides the GL declarations.
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <glm/geometric.hpp>

#include "app/gui_app.h"
#include "renderer/formats/tf/preset_io.h"
#include "renderer/render/camera.h"

namespace tfs::app {

namespace {

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

void App::pinAt(float x, float y) { inspector_.pinAt(x, y, view_); }

void App::updateProbe() {
  const ViewPixels v = viewPixels();
  const bool interacting =
      drags_.camera || drags_.light || editor_.dragging || ImGui::IsAnyItemActive();
  // A multi-channel view: the probe marches the physical mix the view shows.
  std::optional<InspectorController::Mix> mix;
  if (channels_.several() && channelsNote_.empty()) {
    mix.emplace();
    mix->tf = &syncChannels();
    mix->version = channels_.version();
    for (int k = 1; k < channels_.count(); ++k) {
      if (channels_.channel(k).visible) {
        mix->channels.push_back({&doc_.volume->channel(k), &channels_.tfOf(k, doc_.tf)});
      }
    }
  }
  if (inspector_.update(doc_, labels_.version(), view_, v.w, v.h, interacting, caster_.blocks(),
                        mix ? &*mix : nullptr)) {
    writeProbeLog();
  }
}

void App::readProbeGpuPixel() {
  const ProgressiveStatus& st = views_.left().status();
  if (!st.complete || !inspector_.wantsGpuPixel(doc_, st.width, st.height)) {
    return;
  }
  const InspectorController::Inputs& in = inspector_.inputs();
  if (const auto px = views_.left().readFullPixel(in.i, in.j)) {
    inspector_.gpuPixel = glm::dvec4((*px)[0], (*px)[1], (*px)[2], (*px)[3]);
    writeProbeLog();
  }
}

void App::writeProbeLog() {
  const std::optional<ProbeResult>& probe_ = inspector_.probe();
  const InspectorController::Inputs& probeInputs_ = inspector_.inputs();
  const std::optional<glm::dvec4>& probeGpu_ = inspector_.gpuPixel;
  if (options_.probeLog.empty() || !probe_) {
    return;
  }
  if (!hooks_.probeLog) {
    hooks_.probeLog.reset(std::fopen(options_.probeLog.c_str(), "a"));
    if (!hooks_.probeLog) {
      return;
    }
  }
  const ProbeResult& p = *probe_;
  const int y = probeInputs_.h - 1 - probeInputs_.j;
  std::fprintf(hooks_.probeLog.get(),
               "probe size %dx%d pixel %d,%d samples %zu cpu %.7f %.7f %.7f %.7f", probeInputs_.w,
               probeInputs_.h, probeInputs_.i, y, p.samples.size(), p.pixel.r, p.pixel.g, p.pixel.b,
               p.pixel.a);
  if (probeGpu_) {
    std::fprintf(hooks_.probeLog.get(), " gpu %.7f %.7f %.7f %.7f", probeGpu_->r, probeGpu_->g,
                 probeGpu_->b, probeGpu_->a);
  }
  std::fprintf(hooks_.probeLog.get(), " integral %.7f %.7f %.7f %.7f probe_ms %.3f panel_ms %.3f\n",
               p.integral.r, p.integral.g, p.integral.b, p.integral.a, inspector_.probeMs,
               inspector_.panelMs);
  std::fflush(hooks_.probeLog.get());
}

void App::drawInspectorPanel(float x) {
  const auto t0 = std::chrono::steady_clock::now();
  const ImGuiIO& io = ImGui::GetIO();
  const float top = ImGui::GetFrameHeight();
  ImGui::SetNextWindowPos(ImVec2(x, top));
  ImGui::SetNextWindowSize(
      ImVec2(InspectorController::kPanelWidth,
             std::max(100.0f, io.DisplaySize.y - top - p_.editorHeight - ImGui::GetFrameHeight())));
  ImGui::Begin("Ray inspector", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  const std::optional<ProbeResult>& probe_ = inspector_.probe();
  const InspectorController::Inputs& probeInputs_ = inspector_.inputs();
  ui::RayInspectorInput in;
  in.probe = probe_ ? &*probe_ : nullptr;
  in.tf = &doc_.tf;
  in.rangeLo = doc_.volume ? doc_.volume->range[0] : 0.0;
  in.rangeHi = doc_.volume ? doc_.volume->range[1] : 1.0;
  in.pixelX = probeInputs_.i;
  in.pixelY = probeInputs_.h - 1 - probeInputs_.j;
  in.backToFront = doc_.settings.compositing == Compositing::BackToFront;
  in.mip = doc_.settings.mode == RenderMode::MaximumIntensity;
  in.preIntegrated = preIntegrated(doc_.settings);
  in.shadows = doc_.settings.shadows.enabled && !in.mip;
  in.gpuPixel = inspector_.gpuPixel;
  in.gpuNote = inspector_.heldRayMoved(doc_.camera) ? "the camera has moved (the ray is held)"
                                                    : "rendering...";
  in.probeMs = inspector_.probeMs;
  const ui::RayInspectorActions act = ui::drawRayInspector(inspector_.panel, in);
  ImGui::TextDisabled("panel %.2f ms a frame", inspector_.panelMs);
  ImGui::End();
  editor_.probeMarker = inspector_.panel.hoverValue;
  editor_.highlight = inspector_.panel.selection;
  if (act.addBump && doc_.tf.gaussians.size() >= kMaxGaussians) {
    showError("the TF holds " + std::to_string(kMaxGaussians) + " bumps, the most it may");
  } else if (act.addBump) {
    doc_.tf = withBump(doc_.tf, *act.addBump, in.rangeLo, in.rangeHi);
    doc_.tfIsDefault = false;
    editor_.history.commit(doc_.tf);
    say("added a bump at " + std::to_string(act.addBump->centre));
  }
  if (act.addTriangle && doc_.tf.widgets.size() >= kMaxWidgets) {
    showError("the TF holds " + std::to_string(kMaxWidgets) + " widgets, the most it may");
  } else if (act.addTriangle) {
    const auto [v, g] = *act.addTriangle;
    doc_.tf.widgets.push_back(ui::triangleAt(doc_.tf, v, g, in.rangeLo, in.rangeHi));
    doc_.tf.markChanged();
    doc_.tfIsDefault = false;
    editor_.history.commit(doc_.tf);
    editor2D_.selected = static_cast<int>(doc_.tf.widgets.size()) - 1;
    char text[160];
    std::snprintf(text, sizeof text,
                  "added a 2D triangle at v = %.5g, g = %.4g per mm (the editor's Value x "
                  "gradient tab edits it)",
                  v, g);
    say(text, 4.0);
  }
  if (act.exportCsv && probe_) {
    dialogs_.purpose = Dialogs::Purpose::ExportProbe;
    dialogs_.dialog.open("Export the ray as CSV", ui::FileDialog::Mode::Save,
                         dialogFolder("probe", std::filesystem::current_path()), {".csv"},
                         "ray.csv");
  }
  if (act.close) {
    inspector_.close();
    editor_.probeMarker.reset();
    editor_.highlight.reset();
  }
  inspector_.panelMs = msSince(t0);
}

void App::drawPinOverlay() {
  if (!inspector_.active() || !doc_.volume) {
    return;
  }
  const std::optional<ProbeResult>& probe_ = inspector_.probe();
  const InspectorController::Inputs& probeInputs_ = inspector_.inputs();
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  const InspectorController::Pin& pin = inspector_.pin();
  const ImVec2 c(view_.x + 0.5f * view_.w + pin.dx, view_.y + 0.5f * view_.h + pin.dy);
  if (probe_ && inspector_.heldRayMoved(doc_.camera)) {
    // The held ray from the current camera: project its entry and exit into the view.
    const CameraFrame f = resolveCamera(doc_.camera, doc_.volume->extent(),
                                        std::max(1, probeInputs_.w), std::max(1, probeInputs_.h));
    auto project = [&](const glm::dvec3& p, ImVec2& out) {
      const glm::dvec3 d = p - f.eye;
      const double z = f.orthographic ? 1.0 : glm::dot(d, f.forward);
      if (z <= 1e-9) {
        return false;
      }
      const double sx = glm::dot(d, f.right) / (z * f.halfHeight * f.aspect);
      const double sy = glm::dot(d, f.up) / (z * f.halfHeight);
      out = ImVec2(view_.x + static_cast<float>((sx + 1.0) * 0.5) * view_.w,
                   view_.y + static_cast<float>((1.0 - sy) * 0.5) * view_.h);
      return true;
    };
    ImVec2 a;
    ImVec2 b;
    if (project(probe_->entry, a) && project(probe_->exit, b)) {
      dl->AddLine(a, b, IM_COL32(120, 200, 255, 230), 2.0f);
      dl->AddCircleFilled(a, 3.5f, IM_COL32(120, 255, 160, 255));  // entry: nearest the eye
      dl->AddCircleFilled(b, 3.5f, IM_COL32(255, 120, 120, 255));
    }
    return;
  }
  dl->AddCircle(c, 6.0f, IM_COL32(120, 200, 255, 255), 16, 1.5f);
  dl->AddLine(ImVec2(c.x - 11, c.y), ImVec2(c.x - 3, c.y), IM_COL32(120, 200, 255, 255), 1.5f);
  dl->AddLine(ImVec2(c.x + 3, c.y), ImVec2(c.x + 11, c.y), IM_COL32(120, 200, 255, 255), 1.5f);
  dl->AddLine(ImVec2(c.x, c.y - 11), ImVec2(c.x, c.y - 3), IM_COL32(120, 200, 255, 255), 1.5f);
  dl->AddLine(ImVec2(c.x, c.y + 3), ImVec2(c.x, c.y + 11), IM_COL32(120, 200, 255, 255), 1.5f);
}

}  // namespace tfs::app
