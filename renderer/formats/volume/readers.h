// The volume readers, one per format (each in its own source file beside this header). All report
// progress through LoadControl, check sizes before allocating, and throw InputError naming the
// file and the field on bad input. Most callers want loadVolume (volume_loader.h) instead.
#pragma once

#include <string>
#include <vector>

#include "renderer/formats/volume/volume_loader.h"

namespace tfs {

/// Reads a raw file. Throws InputError if the file cannot be opened, is shorter than the spec
/// needs, or the dims are not positive or overflow.
Volume loadRaw(const std::string& path, const RawSpec& spec, LoadControl* control = nullptr);
/// NRRD (attached or detached header; raw or gzip encoding; 3D scalar, or 4D with a leading
/// size-1 axis).
Volume loadNrrd(const std::string& path, LoadControl* control = nullptr);
/// A NRRD's time steps (its last axis when that is of kind time, or list after three space axes),
/// and whether a step reads alone at its offset (raw encoding) or only with the others (gzip).
struct NrrdSeriesInfo {
  int steps = 1;
  bool seekable = true;
};
NrrdSeriesInfo nrrdSeriesInfo(const std::string& path);
/// Step `step` of a NRRD time series (the volume itself for a 3D NRRD, step 0).
Volume loadNrrdStep(const std::string& path, int step, LoadControl* control = nullptr);
/// Every step of a NRRD time series.
std::vector<Volume> loadNrrdSteps(const std::string& path, LoadControl* control = nullptr);
/// NIfTI-1 or NIfTI-2 (.nii, .nii.gz, .hdr/.img) through nifticlib; honours scl_slope/scl_inter
/// and pixdim. int8 becomes int16; int32, uint32 and float64 become float32.
Volume loadNifti(const std::string& path, LoadControl* control = nullptr);
/// Every time step of a NIfTI file (dim[4] > 1; the one volume of a 3D file), read whole.
std::vector<Volume> loadNiftiSteps(const std::string& path, LoadControl* control = nullptr);
/// NumPy .npy (C or Fortran order; a 3D array, x fastest in the volume).
Volume loadNpy(const std::string& path, LoadControl* control = nullptr);
/// NumPy .npz: the first array in the archive.
Volume loadNpz(const std::string& path, LoadControl* control = nullptr);
/// MetaImage .mha (attached) or .mhd (+ data file), raw or zlib-compressed.
Volume loadMetaImage(const std::string& path, LoadControl* control = nullptr);
/// InVesalius project: its main.plist, or the folder holding it (an extracted .inv3).
Volume loadInVesalius(const std::string& path, LoadControl* control = nullptr);
/// DICOM: a folder of slices (sorted by position along the slice normal, not by name; spacing from
/// the positions; rescale slope/intercept applied), or a single (multi-frame) file.
Volume loadDicom(const std::string& path, LoadControl* control = nullptr);
/// Every time step of a DICOM folder whose slices carry several temporal positions
/// (TemporalPositionIdentifier, else TriggerTime; each holding the same number of slices), in
/// time order; the one volume of any other.
std::vector<Volume> loadDicomSteps(const std::string& path, LoadControl* control = nullptr);
/// A stack of 2D slices through OpenImageIO: a folder of images (sorted by name, numbers in names
/// compared as numbers), a glob pattern ("slices/img_*.png"), or one multi-page TIFF. 8- or 16-bit
/// integer or float images; the first channel is used. All slices must share size and type.
Volume loadImageStack(const std::string& pathOrGlob, LoadControl* control = nullptr);
/// An OpenVDB file's first float grid, made dense over its active bounding box (through
/// OpenImageIO's openvdb reader). Refused clearly when the dense grid exceeds kMaxVolumeBytes.
Volume loadOpenVdb(const std::string& path, LoadControl* control = nullptr);
/// OME-Zarr (NGFF 0.4 on zarr v2), or a bare zarr array: the finest level that fits a quarter of
/// the memory, read whole; the channels of a `c` axis; time step 0 (zarr.h has the store itself).
Volume loadOmeZarr(const std::string& path, LoadControl* control = nullptr);

}  // namespace tfs
