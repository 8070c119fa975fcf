// tfstudio render, info and export-paraview, and the checks every subcommand shares.
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>

#include "app/channel_options.h"
#include "app/commands.h"
#include "app/stream_options.h"
#include "renderer/core/error.h"
#include "renderer/core/output_file.h"
#include "renderer/formats/scene/paraview_export.h"
#include "renderer/gpu/channel_renderer.h"
#include "renderer/gpu/headless_context.h"
#include "renderer/gpu/ray_caster.h"
#include "renderer/image/image_io.h"
#include "renderer/render/setting_fields.h"

namespace tfs::app {

void noteIneffectiveOptions(const RenderOptions& o, const RenderSettings& s) {
  // The rule the settings panel greys its fields by (setting_fields.h).
  for (const auto& f : renderFields()) {
    if (*f.flag == '\0' || !o.given(f.flag)) {
      continue;
    }
    if (const char* why = inactiveReason(s, f.name)) {
      std::cerr << "note: " << f.flag << " has no effect here. " << why << "\n";
    }
  }
}

/// Every output is checked before the work (renderer/core/output_file.h has the rule).
void checkOutputFolder(const std::string& out) { checkOutput(out); }

/// The memory a WxH render needs in this process: the GL's float framebuffer (llvmpipe keeps it
/// in process memory), the pixels read back, and a row to convert. Refused up front when the
/// address-space limit (ulimit -v) leaves less than that, naming both.
void checkImageMemory(int width, int height) {
  rlimit lim{};
  if (getrlimit(RLIMIT_AS, &lim) != 0 || lim.rlim_cur == RLIM_INFINITY) {
    return;
  }
  std::ifstream statm("/proc/self/statm");
  std::uint64_t pages = 0;
  statm >> pages;
  const std::uint64_t used = pages * static_cast<std::uint64_t>(sysconf(_SC_PAGESIZE));
  const std::uint64_t pixels =
      static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height);
  // Two float RGBA copies (framebuffer, read-back) and a margin of a quarter for the driver.
  const std::uint64_t need = pixels * 16 * 2 + pixels * 4;
  const std::uint64_t limit = lim.rlim_cur;
  if (used + need > limit) {
    char text[256];
    std::snprintf(text, sizeof text,
                  "--size %dx%d: needs about %.0f MiB for the image, but the address-space limit "
                  "(ulimit -v) leaves %.0f MiB",
                  width, height, static_cast<double>(need) / 1048576.0,
                  static_cast<double>(limit > used ? limit - used : 0) / 1048576.0);
    throw InputError(text);
  }
}

namespace {

int runRender(const RenderOptions& o, const StreamOptions& stream, const std::string& out) {
  checkOutputFolder(out);
  checkImageWritable(out);
  if (streams(o, stream)) {
    return runStreamedRender(o, stream, out);
  }
  {
    int w = 0;
    int h = 0;
    if (o.scenePath.empty()) {
      parseSize(o.size, w, h);
      checkImageMemory(w, h);
    }
  }
  const auto tLoad = std::chrono::steady_clock::now();
  ResolvedRender r = resolveRender(o);
  const double loadMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - tLoad).count();
  std::cout << "loaded " << r.volume.source << " (" << r.volume.dims[0] << "x" << r.volume.dims[1]
            << "x" << r.volume.dims[2] << " " << voxelTypeName(r.volume.type) << ", values "
            << r.volume.range[0] << " .. " << r.volume.range[1] << ", orientation "
            << r.volume.orientation << ") in " << loadMs << " ms\n";
  for (const std::string& w : r.volume.warnings) {
    std::cerr << "warning: " << w << "\n";
  }
  if (r.labels) {
    std::cout << "labels " << r.labels->source << ": " << r.labels->present.size()
              << " ids (largest " << r.labels->maxId() << "), table "
              << (r.labelTable.source.empty() ? "distinct colours" : r.labelTable.source)
              << ", mode " << kLabelModeNames[static_cast<int>(r.labelMode)] << "\n";
    for (const std::string& w : r.labels->warnings) {
      std::cerr << "warning: " << w << "\n";
    }
  }
  noteIneffectiveOptions(o, r.settings);
  checkImageMemory(r.width, r.height);
  HeadlessContext context;
  gl::checkTargetSize(r.width, r.height);
  gl::OffscreenTarget target(r.width, r.height);
  const Viewport viewport{target.framebuffer(), 0, 0, r.width, r.height};
  RenderStats stats;
  std::chrono::steady_clock::time_point t0;
  if (rendersChannels(r)) {
    describeChannels(r);
    ChannelRenderer channels;
    channels.consumeVolume(r.volume, o.maxBrick);
    applyLabels(r, channels);
    t0 = std::chrono::steady_clock::now();
    stats = channels.render(channelLayers(r), r.settings, r.camera, viewport, true);
  } else {
    RayCaster caster;
    caster.consumeVolume(r.volume, o.maxBrick);  // no CPU copy is needed after the upload
    applyLabels(r, caster);
    t0 = std::chrono::steady_clock::now();
    stats = caster.render(r.tf, r.settings, r.camera, viewport, true);
  }
  auto pixels = target.readPixels();
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  gl::checkErrors("render");
  if (o.opaque) {
    for (std::size_t i = 3; i < pixels.size(); i += 4) {
      pixels[i] = 1.0f;
    }
  }
  writeImage(out, r.width, r.height, pixels);
  std::cout << "wrote " << out << " (" << r.width << "x" << r.height << ", " << stats.rays
            << " rays, " << stats.samples << " samples, " << ms << " ms)\n";
  return kExitOk;
}

int runInfo() {
  HeadlessContext context;
  const GlInfo info = queryGlInfo();
  std::cout << "context:        " << context.description() << "\n"
            << "GL vendor:      " << info.vendor << "\n"
            << "GL renderer:    " << info.renderer << "\n"
            << "GL version:     " << info.version << "\n"
            << "GLSL version:   " << info.glslVersion << "\n"
            << "max 3D texture: " << info.max3DTextureSize << "\n"
            << "max 2D texture: " << info.maxTextureSize << "\n"
            << "max viewport:   " << info.maxViewportWidth << "x" << info.maxViewportHeight << "\n"
            << "max SSBO block: " << info.maxSsboSize << " bytes\n";
  return kExitOk;
}

int runExportParaView(const RenderOptions& o, const std::string& out) {
  checkOutputFolder(out);
  ResolvedRender r = resolveRender(o);
  if (rendersChannels(r)) {
    // ParaView's volume representation classifies one array through one TF.
    useSingleChannel(r, "tfstudio export-paraview");
    std::cerr << "note: the script carries the one visible channel (ParaView's volume "
                 "representation classifies one array through one TF)\n";
  }
  ParaViewView view;
  view.volume = &r.volume;
  view.raw = resolveRaw(o);
  view.tf = r.tf;
  view.settings = r.settings;
  view.camera = r.camera;
  view.width = r.width;
  view.height = r.height;
  if (r.labels && r.labelMode == LabelMode::Mask) {
    view.labelsNotCarried = r.labels->source;
  }
  for (const std::string& f : exportParaView(view, out)) {
    std::cout << "wrote " << f << "\n";
  }
  std::cout << "render it with: pvbatch " << out << " IMAGE.png   (or mpiexec -n N pvbatch ...)\n";
  if (!r.tf.widgets.empty()) {
    std::cerr << "note: ParaView's 2D boxes are Gaussians cut at their edges: the script carries "
                 "the widgets as the nearest boxes and says what differs\n";
  }
  if (r.settings.shadows.enabled && r.settings.mode == RenderMode::Composite) {
    std::cerr << "note: shadows become VTK's volumetric scattering (GlobalIlluminationReach 1, "
                 "VolumetricScatteringBlending "
              << (r.settings.shading.enabled ? "1" : "2")
              << "): the nearest ParaView has; the script says what differs\n";
  }
  if (!view.labelsNotCarried.empty()) {
    std::cerr << "note: the label map is not carried (ParaView's volume representation classifies "
                 "one array through one TF): the script renders the TF alone and says so\n";
  }
  if (!r.tf.gradientOpacity.empty()) {
    std::cerr << "note: the gradient opacity goes onto VTK's volume property of the process that "
                 "runs the script: under mpiexec, run pvbatch --symmetric\n";
  }
  return 0;
}

}  // namespace

Command addRenderCommand(CLI::App& cli) {
  struct Args {
    RenderOptions render;
    StreamOptions stream;
    std::string out;
  };
  auto a = std::make_shared<Args>();
  auto* cmd = cli.add_subcommand("render", "Render a volume headless to an image file");
  addRenderOptions(*cmd, a->render);
  addStreamOptions(*cmd, a->stream);
  cmd->add_option("-o,--output", a->out, "Output image (.png 8-bit; .exr/.tif/.tiff float)")
      ->required();
  return {cmd, [a] { return runRender(a->render, a->stream, a->out); }};
}

Command addInfoCommand(CLI::App& cli) {
  return {cli.add_subcommand("info", "Print the OpenGL vendor, renderer, version and limits"),
          [] { return runInfo(); }};
}

Command addExportCommand(CLI::App& cli) {
  struct Args {
    RenderOptions render;
    std::string out;
  };
  auto a = std::make_shared<Args>();
  auto* cmd = cli.add_subcommand(
      "export-paraview",
      "Write a pvpython script that renders this view with ParaView (pvbatch SCRIPT.py IMAGE.png, "
      "or mpiexec -n N pvbatch SCRIPT.py IMAGE.png across N ranks)");
  addRenderOptions(*cmd, a->render);
  cmd->add_option("-o,--output", a->out, "The script to write (.py)")->required();
  return {cmd, [a] { return runExportParaView(a->render, a->out); }};
}

}  // namespace tfs::app
