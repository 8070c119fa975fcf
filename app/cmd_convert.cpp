// tfstudio convert (docs/contract.md §12): any volume TF Studio reads, as an OME-Zarr pyramid
// that napari, Python's zarr and TF Studio open.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "app/commands.h"
#include "renderer/core/error.h"
#include "renderer/formats/volume/zarr_write.h"

namespace tfs::app {

namespace {

struct ConvertArgs {
  RenderOptions render;  ///< the volume and how it is read
  std::string out;
  int chunk = 64;
  int levels = 0;
  std::string codec = "blosc-zstd";
  bool labels = false;
};

/// The store's folder must be new and its parent a writable folder.
void checkStoreTarget(const std::string& out) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(fs::symlink_status(out, ec))) {
    throw InputError(out +
                     ": exists; remove it or give another name (a store is never written "
                     "over)");
  }
  fs::path parent = fs::path(out).parent_path();
  if (parent.empty()) {
    parent = ".";
  }
  if (!fs::is_directory(parent, ec)) {
    throw InputError(out + ": folder " + parent.string() + " does not exist");
  }
  if (access(parent.c_str(), W_OK) != 0) {
    throw InputError(out + ": folder " + parent.string() + " is not writable");
  }
}

int runConvert(const ConvertArgs& a) {
  zarr::WriteOptions o;
  if (!zarr::parseWriteCodec(a.codec, o.codec)) {
    throw InputError("--compressor: '" + a.codec +
                     "': expected blosc-zstd, blosc-lz4, zlib or none");
  }
  o.chunk = a.chunk;
  o.levels = a.levels;
  o.labels = a.labels;
  checkStoreTarget(a.out);
  const auto t0 = std::chrono::steady_clock::now();
  const Volume v = loadVolumeAtTime(a.render.volume, resolveRaw(a.render),
                                    resolveLoadOptions(a.render), resolveTime(a.render));
  for (const std::string& w : v.warnings) {
    std::cerr << "warning: " << w << "\n";
  }
  const bool bar = isatty(STDERR_FILENO) != 0;
  int shown = -1;
  o.progress = [&](double f) {
    const int pct = static_cast<int>(f * 100.0);
    if (pct != shown && (bar || pct % 25 == 0)) {
      shown = pct;
      std::fprintf(stderr, bar ? "\rconverting: %3d%%" : "converting: %3d%%\n", pct);
    }
  };
  const zarr::WriteReport r = zarr::writeOmeZarr(v, a.out, o);
  if (bar) {
    std::fputc('\n', stderr);
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "wrote " << a.out << " (OME-Zarr 0.4, " << r.levels.size() << " level"
            << (r.levels.size() == 1 ? "" : "s") << ":";
  for (const auto& d : r.levels) {
    std::cout << " " << d[0] << "x" << d[1] << "x" << d[2];
  }
  std::cout << "; " << v.channelCount() << " channel" << (v.channelCount() == 1 ? "" : "s") << ", "
            << voxelTypeName(v.type) << ", " << a.codec << ", chunks " << a.chunk << "^3; "
            << r.chunksWritten << " chunks written, " << r.chunksEmpty << " empty left out; "
            << r.bytes << " bytes; " << static_cast<int>(s * 1000.0) << " ms)\n";
  return kExitOk;
}

}  // namespace

Command addConvertCommand(CLI::App& cli) {
  auto a = std::make_shared<ConvertArgs>();
  auto* cmd = cli.add_subcommand(
      "convert",
      "Write a volume as an OME-Zarr pyramid (NGFF 0.4; docs/contract.md §12): level 0 is the "
      "volume, each next level averages 2x2x2 blocks, until the largest side fits one chunk");
  a->render.command = cmd;
  cmd->add_option("VOLUME", a->render.volume, "Volume: a file, folder, glob or synthetic:...")
      ->required();
  cmd->add_option("-o,--output", a->out, "The store to write (a new folder, e.g. ct.ome.zarr)")
      ->required();
  addInteger(*cmd, "--chunk", a->chunk, 8, 512, "Chunk edge in voxels (chunks of B^3)")
      ->capture_default_str();
  addInteger(*cmd, "--levels", a->levels, 1, 32,
             "At most this many levels (default: until the largest side fits one chunk)");
  cmd->add_option("--compressor", a->codec, "blosc-zstd, blosc-lz4, zlib or none")
      ->check(CLI::IsMember({"blosc-zstd", "blosc-lz4", "zlib", "none"}))
      ->capture_default_str();
  cmd->add_flag("--labels", a->labels,
                "VOLUME is a label map: each level takes the most frequent id of its 2x2x2 "
                "block, not the mean");
  addVolumeReadOptions(*cmd, a->render);
  return {cmd, [a] { return runConvert(*a); }};
}

}  // namespace tfs::app
