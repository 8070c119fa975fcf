// Transfer-function interchange with other tools: import ParaView/VTK colour-map JSON, 3D Slicer
// volume properties (.vp and presets.xml), Inviwo .itf, Voreen .tfi, ImageVis3D .1dt and .2dt and
// our own presets; export ParaView JSON and .1dt. The format is detected from the content, then the
// extension.
//
// Opacity semantics (see README "Transfer-function interchange"): every imported alpha is taken as
// the opacity of one sample one voxel long (referenceStep 1), which is what Slicer means (its
// opacity unit distance is the volume's smallest spacing) and what VTK/ParaView mean for unit
// spacing; Inviwo's alpha is per 1/150 of the volume, converted when the volume is known.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "renderer/tf/transfer_function.h"

namespace tfs {

struct TfImport {
  std::string format;                 ///< "tfstudio", "paraview", "slicer-vp", ...
  std::vector<TransferFunction> tfs;  ///< one or more (ParaView and Slicer files hold many)
  std::vector<std::string> warnings;  ///< what was approximated, per map ("NAME: ...")
};

/// Reads every transfer function in `path`. `volumeDims` (optional, all > 0) lets formats whose
/// opacity is relative to the volume size (Inviwo) convert to a reference step in voxels;
/// `volumeGradientMax` (optional, > 0: the volume's largest gradient per mm) does the same for
/// formats whose gradient axis is relative (ImageVis3D .2dt). Throws InputError naming the file
/// and the problem.
TfImport importTransferFunctions(const std::string& path, std::array<int, 3> volumeDims = {0, 0, 0},
                                 double volumeGradientMax = 0.0);

/// The TF `path` names: "FILE" (the first one in it) or "FILE#NAME" (the one called NAME).
/// Throws InputError when there is none by that name (listing a few that exist).
TransferFunction loadAnyTransferFunction(const std::string& spec,
                                         std::vector<std::string>* warnings = nullptr,
                                         std::array<int, 3> volumeDims = {0, 0, 0},
                                         double volumeGradientMax = 0.0);

/// The key under which an imported ParaView map keeps the value range its points were written
/// over (TransferFunction::extra, JSON "[lo, hi]"): the map itself is normalized, stretched to
/// the data as ParaView applies a preset by default.
inline constexpr const char* kPresetRangeKey = "tfstudio.presetRange";
/// ParaView's "use preset range": puts the map's points back at the values its file wrote them
/// at (the TF becomes one in data units). False, and `tf` unchanged, when it carries no range.
bool usePresetRange(TransferFunction& tf);

/// True when the file `spec` names is read against its volume's largest gradient (an ImageVis3D
/// .2dt): callers compute that only then.
bool needsVolumeGradientMax(const std::string& spec);

/// ParaView colour-map JSON (a list with one map): RGBPoints and Points in data units (a normalized
/// TF is mapped onto [lo, hi]); Gaussians are sampled into the opacity points.
std::string exportParaViewJson(const TransferFunction& tf, double lo, double hi);
/// ImageVis3D .1dt: `n` lines "r g b a" sampled evenly over [lo, hi] (non-associated colour).
std::string export1dt(const TransferFunction& tf, int n, double lo, double hi);

/// Writes an export atomically, the format from the extension (.json: ParaView, .1dt). Throws
/// Error.
void exportTransferFunction(const TransferFunction& tf, const std::string& path, double lo,
                            double hi);

}  // namespace tfs
