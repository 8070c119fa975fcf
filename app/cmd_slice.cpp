// tfstudio slice (docs/contract.md §4, §9): one patient plane of a volume to an image, one pixel
// per in-plane voxel, through the TF or a window.
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>

#include "app/channel_options.h"
#include "app/commands.h"
#include "renderer/core/checked_number.h"
#include "renderer/core/error.h"
#include "renderer/image/image_io.h"
#include "renderer/render/setting_fields.h"
#include "renderer/render/slice.h"

namespace tfs::app {

namespace {

struct SliceArgs {
  RenderOptions render;  ///< the volume, --tf, --raw-*, --background
  std::string plane;
  int index = -1;
  std::string window;
  double labelFill = 0.5;
  std::string labelOutline = "on";
  std::string out;
};

/// A slice image holds one float RGBA pixel per in-plane voxel: refused before it is made when
/// that is more than half this machine's memory, or more than the address-space limit (ulimit
/// -v) leaves.
void checkSliceMemory(const Volume& volume, const std::string& plane, const SliceAxes& axes) {
  const auto pageSize = static_cast<std::uint64_t>(std::max(sysconf(_SC_PAGESIZE), 1L));
  std::uint64_t room =
      static_cast<std::uint64_t>(std::max(sysconf(_SC_PHYS_PAGES), 0L)) * pageSize / 2;
  rlimit lim{};
  if (getrlimit(RLIMIT_AS, &lim) == 0 && lim.rlim_cur != RLIM_INFINITY) {
    std::ifstream statm("/proc/self/statm");
    std::uint64_t pages = 0;
    statm >> pages;
    const std::uint64_t used = pages * pageSize;
    room = std::min<std::uint64_t>(room, lim.rlim_cur > used ? lim.rlim_cur - used : 0);
  }
  const std::uint64_t pixels =
      static_cast<std::uint64_t>(axes.width) * static_cast<std::uint64_t>(axes.height);
  const std::uint64_t need = pixels * 16 + static_cast<std::uint64_t>(axes.width) * 16;
  if (need > room) {
    char text[160];
    std::snprintf(text, sizeof text, "%dx%d pixels need %.0f MiB, and %.0f MiB are free for it",
                  axes.width, axes.height, static_cast<double>(need) / 1048576.0,
                  static_cast<double>(room) / 1048576.0);
    throw InputError(volume.source + ": the " + plane + " plane is too large for an image of " +
                     "one pixel per voxel (" + text + "); `tfstudio render` shows the whole " +
                     "volume at any --size");
  }
}

int runSlice(const SliceArgs& a) {
  const std::optional<SlicePlane> plane = parseSlicePlane(a.plane);
  if (!plane) {
    throw InputError("--plane: '" + a.plane + "': expected axial, coronal or sagittal");
  }
  if (!a.window.empty() && !a.render.tfPath.empty()) {
    throw InputError("--window and --tf: give one (a window shows grey, a TF its colours)");
  }
  if (a.render.volume.empty()) {
    throw InputError("VOLUME is required (a file, folder, glob or synthetic:...)");
  }
  checkOutputFolder(a.out);
  checkImageWritable(a.out);
  std::vector<double> window;
  if (!a.window.empty()) {
    window = parseNumberList(a.window, "--window", 2, {-1e300, 1e300});
    if (!(window[1] > 0.0)) {
      throw InputError("--window: '" + a.window + "': the width must be above 0");
    }
  }
  Volume volume = loadVolumeAtTime(a.render.volume, resolveRaw(a.render),
                                   resolveLoadOptions(a.render), resolveTime(a.render));
  for (const std::string& w : volume.warnings) {
    std::cerr << "warning: " << w << "\n";
  }
  const SliceAxes axes = sliceAxes(volume, *plane);
  checkSliceMemory(volume, a.plane, axes);
  const int index = a.index < 0 ? axes.count / 2 : a.index;
  if (index >= axes.count) {
    throw InputError("--index " + std::to_string(index) + ": the " + a.plane + " plane of " +
                     volume.source + " has " + std::to_string(axes.count) + " slices (0.." +
                     std::to_string(axes.count - 1) + ")");
  }
  SliceLook look;
  TransferFunction tf;
  ResolvedRender channels;
  if (volume.channelCount() > 1 || !a.render.channelSpecs.empty()) {
    // Every channel rendered (or those listed), each through its TF, summed (docs/contract.md
    // §11); a window shows one channel in grey.
    channels.tf = a.render.tfPath.empty()
                      ? TransferFunction::defaultRamp(volume.range[0], volume.range[1])
                      : resolveTransferFunction(a.render, volume);
    channels.volume = std::move(volume);
    resolveChannels(a.render, channels);
    if (!window.empty()) {
      useSingleChannel(channels, "tfstudio slice --window");
    }
    volume = std::move(channels.volume);
    channels.volume = Volume{};
    if (window.empty()) {
      look.channels = channelLayers(channels);
    }
  }
  if (!look.channels.empty()) {
    // The channels' TFs, above.
  } else if (!a.render.tfPath.empty()) {
    tf = resolveTransferFunction(a.render, volume);
    look.tf = &tf;
  } else if (!window.empty()) {
    look.windowCentre = window[0];
    look.windowWidth = window[1];
  } else {
    // The whole value range, as a viewer opens a scan it knows nothing of.
    look.windowCentre = 0.5 * (volume.range[0] + volume.range[1]);
    look.windowWidth = std::max(volume.range[1] - volume.range[0], 1e-12);
  }
  if (a.render.given("--background")) {
    const FieldValue bg =
        parseFieldText(renderField("render.background"), a.render.fieldTexts.at("--background"));
    const auto& v = std::get<std::vector<double>>(bg);
    look.background = {v[0], v[1], v[2]};
  }
  ResolvedRender labelled;
  labelled.volume = std::move(volume);
  resolveLabels(a.render, std::nullopt, "", labelled);
  if (labelled.labels && labelled.labelMode == LabelMode::Mask) {
    look.labels = &*labelled.labels;
    look.labelTable = &labelled.labelTable;
    look.labelFill = a.labelFill;
    look.labelOutline = a.labelOutline == "on";
    for (const std::string& w : labelled.labels->warnings) {
      std::cerr << "warning: " << w << "\n";
    }
  }
  const Volume& v = labelled.volume;
  writeImage(a.out, axes.width, axes.height, renderSlice(v, axes, index, look));
  const char* axisNames = "ijk";
  std::cout << "wrote " << a.out << " (" << a.plane << " slice " << index << " of " << axes.count
            << " along voxel axis " << axisNames[axes.normal] << ", " << axes.width << "x"
            << axes.height << (look.labels != nullptr ? ", labels over it" : "") << "; left "
            << axes.edges[0] << ", right " << axes.edges[1] << ", top " << axes.edges[2]
            << ", bottom " << axes.edges[3] << ")\n";
  return kExitOk;
}

}  // namespace

Command addSliceCommand(CLI::App& cli) {
  auto a = std::make_shared<SliceArgs>();
  auto* cmd = cli.add_subcommand(
      "slice",
      "Write one patient plane of a volume as an image (docs/contract.md §9): axial from the feet, "
      "coronal from the front, sagittal from the left; one pixel per in-plane voxel");
  a->render.command = cmd;
  addChannelOptions(*cmd, a->render);
  cmd->add_option("VOLUME", a->render.volume, "Volume: a file, folder, glob or synthetic:...")
      ->required();
  cmd->add_option("--plane", a->plane, "axial, coronal or sagittal")->required();
  addInteger(*cmd, "--index", a->index, 0, 1 << 20,
             "The slice (from 0) along the voxel axis closest to the plane's normal (default: "
             "the middle one)");
  cmd->add_option("--tf", a->render.tfPath,
                  "Colour the slice by this TF (its colour with its opacity over the background)");
  addTfRangeOption(*cmd, a->render);
  cmd->add_option("--window", a->window,
                  "Grey through a window CENTRE,WIDTH in data units (default: the value range)");
  cmd->add_option("--background", a->render.fieldTexts["--background"],
                  "Behind the TF's colours: R,G,B in [0, 1] (default 0,0,0)");
  addVolumeReadOptions(*cmd, a->render);
  addLabelOptions(*cmd, a->render);
  addNumber(*cmd, "--label-fill", a->labelFill, ranges::kLabelFill,
            "With --labels: how strongly each label's colour fills its voxels (0: not at all, as "
            "Slicer's outline mode)");
  cmd->add_option("--label-outline", a->labelOutline,
                  "With --labels: each label's boundary drawn in its full colour (on, off)")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  cmd->add_option("-o,--output", a->out, "Output image (.png 8-bit; .exr/.tif/.tiff float)")
      ->required();
  return {cmd, [a] { return runSlice(*a); }};
}

}  // namespace tfs::app
