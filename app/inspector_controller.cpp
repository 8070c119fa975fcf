#include "app/inspector_controller.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace tfs::app {

void InspectorController::pinAt(float x, float y, const ViewRect& view) {
  pin_.active = true;
  pin_.pending = false;
  pin_.dx = x - (view.x + 0.5f * view.w);
  pin_.dy = y - (view.y + 0.5f * view.h);
  panel.holdRay = false;
  probe_.reset();
}

void InspectorController::pinPixelLater(int x, int y) {
  pin_.active = true;
  pin_.pending = true;
  pin_.pendingX = x;
  pin_.pendingY = y;
}

void InspectorController::close() {
  pin_.active = false;
  probe_.reset();
  gpuPixel.reset();
}

bool InspectorController::pixel(const ViewRect& view, int vw, int vh, int& i, int& j) const {
  const float sx = static_cast<float>(vw) / std::max(view.w, 1.0f);
  const float sy = static_cast<float>(vh) / std::max(view.h, 1.0f);
  const auto px = static_cast<int>(std::floor((0.5f * view.w + pin_.dx) * sx));
  const auto top = static_cast<int>(std::floor((0.5f * view.h + pin_.dy) * sy));
  i = px;
  j = vh - 1 - top;
  return px >= 0 && px < vw && top >= 0 && top < vh;
}

bool InspectorController::update(const Document& doc, std::uint64_t labelsVersion,
                                 const ViewRect& view, int vw, int vh, bool interacting,
                                 const BlockRanges& blocks, const Mix* mix) {
  if (!pin_.active || !doc.volume) {
    return false;
  }
  if (pin_.pending) {
    pin_.dx = (pin_.pendingX + 0.5f) * view.w / static_cast<float>(vw) - 0.5f * view.w;
    pin_.dy = (pin_.pendingY + 0.5f) * view.h / static_cast<float>(vh) - 0.5f * view.h;
    pin_.pending = false;
  }
  Inputs in;
  in.volume = doc.volume.get();
  in.tfVersion = doc.tf.version();
  in.settings = doc.settings;
  in.mixVersion = mix != nullptr ? mix->version + 1 : 0;
  if (doc.labels && doc.labelMode == LabelMode::Mask) {
    in.labels = doc.labels.get();
    in.labelsVersion = labelsVersion;
  }
  int i = 0;
  int j = 0;
  const bool inside = pixel(view, vw, vh, i, j);
  if (!panel.holdRay || pin_.heldW == 0) {
    pin_.heldW = vw;
    pin_.heldH = vh;
    pin_.heldCamera = doc.camera;
    pin_.heldI = i;
    pin_.heldJ = j;
  }
  in.camera = pin_.heldCamera;
  in.w = pin_.heldW;
  in.h = pin_.heldH;
  in.i = pin_.heldI;
  in.j = pin_.heldJ;
  if (!panel.holdRay && !inside) {
    probe_.reset();
    return false;
  }
  // While a drag goes on, the fine integral (most of the probe's time on long rays) waits.
  if (probe_ && in == inputs_ && (interacting || fine_)) {
    return false;
  }
  const auto t0 = std::chrono::steady_clock::now();
  ProbeRequest req;
  req.width = in.w;
  req.height = in.h;
  req.i = in.i;
  req.j = in.j;
  req.integralStep = interacting ? 0.0 : 0.01;
  req.labels = in.labels;
  req.labelTable = in.labels != nullptr ? &doc.labelTable : nullptr;
  fine_ = !interacting;
  if (mix != nullptr) {
    req.mix = mix->channels;
  }
  probe_ = probeRay(*doc.volume, mix != nullptr ? *mix->tf : doc.tf, doc.settings, in.camera, req,
                    blocks);
  probeMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  inputs_ = in;
  gpuPixel.reset();
  return true;
}

bool InspectorController::wantsGpuPixel(const Document& doc, int w, int h) const {
  // A finished full image is of the current TF, settings and camera; it must be of this very ray:
  // the same camera and image size as the probe's.
  return pin_.active && probe_ && !gpuPixel && inputs_.camera == doc.camera && w == inputs_.w &&
         h == inputs_.h && inputs_.tfVersion == doc.tf.version() &&
         inputs_.settings == doc.settings;
}

}  // namespace tfs::app
