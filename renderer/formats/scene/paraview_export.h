// The hand-off to ParaView (docs/contract.md §4 export-paraview): a pvpython script that renders
// the view TF Studio shows with ParaView's own readers and volume mapper, on one machine (pvbatch)
// or across MPI ranks (mpiexec -n N pvbatch, IceT compositing).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "renderer/formats/volume/volume_loader.h"
#include "renderer/render/render_settings.h"
#include "renderer/tf/transfer_function.h"
#include "renderer/volume/volume.h"

namespace tfs {

struct ParaViewView {
  const Volume* volume = nullptr;
  std::optional<RawSpec> raw;  ///< how the volume was read when it is a raw file
  TransferFunction tf;
  RenderSettings settings;
  Camera camera;
  int width = 512;
  int height = 512;
  /// A label map in mode mask: not carried (ParaView's volume representation classifies one
  /// array through one TF); the script names it and says so.
  std::string labelsNotCarried;
};

/// How the script opens the volume: with ParaView's reader for the file's format (NRRD with raw
/// encoding, NIfTI, MetaImage, raw), or from a raw copy written beside the script for formats
/// ParaView reads differently or not at all (DICOM series, TIFF/PNG stacks, InVesalius, NumPy,
/// OpenVDB, compressed NRRD, synthetic volumes).
struct ParaViewSource {
  enum class Kind { File, Raw } kind = Kind::Raw;
  std::string path;  ///< absolute; for a copy, beside the script
  bool copy = false;
  bool bigEndian = false;
  std::string reason;  ///< why a copy (for the script's comment)
};
ParaViewSource paraViewSource(const ParaViewView& view, const std::string& scriptPath);

/// The script's text (pure: writes nothing).
std::string paraViewScript(const ParaViewView& view, const ParaViewSource& source);

/// Writes the script (and the raw copy, when one is needed) atomically. Returns the files written.
/// Throws Error naming the file that could not be written.
std::vector<std::string> exportParaView(const ParaViewView& view, const std::string& scriptPath);

}  // namespace tfs
