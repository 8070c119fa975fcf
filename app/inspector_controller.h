// The ray inspector's controller: the pinned pixel (kept as an offset from the view's centre, so
// that it stays on the same ray when the panel narrows the view), the held ray, and the CPU probe
// of it, made again only when what it depends on changed (the fine integral waits until the input
// settles). It knows nothing of windows or GL: App draws the panel and reads the GPU's pixel, and
// tests drive it without a display.
#pragma once

#include <cstdint>
#include <optional>

#include <glm/vec4.hpp>

#include "app/document.h"
#include "app/view_rect.h"
#include "renderer/render/empty_space.h"
#include "renderer/render/ray_probe.h"
#include "ui/ray_inspector.h"

namespace tfs::app {

class InspectorController {
 public:
  static constexpr float kPanelWidth = 430.0f;  ///< the panel beside the view (ImGui pixels)

  struct Pin {
    bool active = false;
    bool pending = false;  ///< --pin: placed at the first frame, when the view is laid out
    int pendingX = 0;
    int pendingY = 0;
    float dx = 0.0f;  ///< from the view's centre (ImGui pixels)
    float dy = 0.0f;
    Camera heldCamera;  ///< the camera the held ray was pinned with
    int heldW = 0;
    int heldH = 0;
    int heldI = 0;
    int heldJ = 0;
  };
  /// What the probe was made of; a probe is made again when any of it changes.
  struct Inputs {
    const Volume* volume = nullptr;
    std::uint64_t tfVersion = 0;
    RenderSettings settings;
    Camera camera;
    int w = 0, h = 0, i = 0, j = 0;
    const LabelMap* labels = nullptr;  ///< in mode mask
    std::uint64_t labelsVersion = 0;
    std::uint64_t mixVersion = 0;  ///< the channels' version with a mix (0 without)
    bool operator==(const Inputs&) const = default;
  };

  bool active() const { return pin_.active; }
  const Pin& pin() const { return pin_; }
  /// Pins the pixel under (x, y) of `view` (ImGui coordinates); the held ray is let go.
  void pinAt(float x, float y, const ViewRect& view);
  /// --pin X,Y: the pixel of the view's image, placed once the view is laid out.
  void pinPixelLater(int x, int y);
  /// The inspector closes: no pin, no probe.
  void close();
  /// The pinned pixel of a `vw` x `vh` image of `view` (i right, j up); false when outside.
  bool pixel(const ViewRect& view, int vw, int vh, int& i, int& j) const;

  /// Probes the pinned ray of the document's view (`vw` x `vh` pixels of `view`) when its inputs
  /// changed, coarsely while `interacting`; true when it made a new probe (the GPU's pixel is then
  /// asked for again).
  /// A multi-channel view's physical mix as the probe marches it: the TF of the document's volume
  /// (channel 0: its own, or transparent when hidden), the visible further channels, and the
  /// channels' version (ChannelsController::version()).
  struct Mix {
    const TransferFunction* tf = nullptr;
    std::vector<ProbeRequest::MixChannel> channels;
    std::uint64_t version = 0;
  };
  bool update(const Document& doc, std::uint64_t labelsVersion, const ViewRect& view, int vw,
              int vh, bool interacting, const BlockRanges& blocks, const Mix* mix = nullptr);
  /// True while a finished image of `w` x `h` for the document as it is now would show the
  /// probed ray, and the GPU's pixel has not been read yet.
  bool wantsGpuPixel(const Document& doc, int w, int h) const;

  const std::optional<ProbeResult>& probe() const { return probe_; }
  const Inputs& inputs() const { return inputs_; }
  /// The camera moved away from the held ray's.
  bool heldRayMoved(const Camera& now) const { return panel.holdRay && !(inputs_.camera == now); }

  ui::RayInspectorState panel;
  std::optional<glm::dvec4> gpuPixel;  ///< the GPU's colour of the probed pixel, once read
  double probeMs = 0.0;
  double panelMs = 0.0;

 private:
  Pin pin_;
  std::optional<ProbeResult> probe_;
  Inputs inputs_;
  bool fine_ = false;  ///< the probe has its fine integral
};

}  // namespace tfs::app
