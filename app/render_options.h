// Command-line options shared by `tfstudio render`, `tfstudio bench` and the GUI (DESIGN.md §4).
#pragma once

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

#include "renderer/formats/volume/volume_loader.h"
#include "renderer/render/render_settings.h"
#include "renderer/tf/transfer_function.h"
#include "renderer/volume/volume.h"

namespace tfs::app {

struct RenderOptions {
  std::string volume;
  std::string tfPath;
  std::string size = "512x512";
  double step = 0.5;
  std::optional<double> referenceStep;
  std::string compositing = "front-to-back";
  std::string earlyTermination = "on";
  double ertThreshold = 0.99;
  std::string opacityCorrection = "on";
  std::string associated = "on";
  std::string jitter = "off";
  std::string filtering = "exact";
  std::string skipping = "on";
  std::string projection = "perspective";
  double azimuth = 30.0;
  double elevation = 20.0;
  double zoom = 1.0;
  std::string background = "0,0,0";
  std::string rawDims;
  std::string rawType;
  std::string rawSpacing = "1,1,1";
  bool rawBigEndian = false;
  bool opaque = false;

  CLI::Option* earlyTerminationOpt = nullptr;
  CLI::Option* ertThresholdOpt = nullptr;
};

/// Adds the render options to `cmd`; `volumeRequired` for render/bench, optional for the GUI.
void addRenderOptions(CLI::App& cmd, RenderOptions& o, bool volumeRequired);

/// Resolved inputs of a render. Throws InputError on a bad value (naming the option).
struct ResolvedRender {
  Volume volume;
  TransferFunction tf;
  RenderSettings settings;
  Camera camera;
  int width = 512;
  int height = 512;
};
RenderSettings resolveSettings(const RenderOptions& o);
Camera resolveCamera(const RenderOptions& o);
void parseSize(const std::string& text, int& width, int& height);
std::optional<RawSpec> resolveRaw(const RenderOptions& o);
/// Loads --tf (or makes the default ramp over the volume's range).
TransferFunction resolveTransferFunction(const RenderOptions& o, const Volume& volume);
ResolvedRender resolveRender(const RenderOptions& o);

}  // namespace tfs::app
