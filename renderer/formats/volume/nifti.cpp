// NIfTI-1 and NIfTI-2 through nifticlib.
#include "renderer/formats/volume/readers.h"

#include <nifti/nifti2_io.h>
#include <zlib.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "renderer/core/error.h"
#include "renderer/core/text_util.h"
#include "renderer/formats/volume/io_util.h"

namespace tfs {
namespace fs = std::filesystem;
using namespace detail;  // NOLINT(google-build-using-namespace): the loaders' own helpers

// ---------------------------------------------------------------------------------------------
// NIfTI
// ---------------------------------------------------------------------------------------------
namespace {

/// Patient orientation: the sform when its code is > 0, else the qform when its code is > 0
/// (NIfTI's RAS+ turned into LPS by negating x and y), else none.
void readNiftiOrientation(const nifti_image& h, Volume& v) {
  const nifti_dmat44* m = nullptr;
  const char* which = nullptr;
  if (h.sform_code > 0) {
    m = &h.sto_xyz;
    which = "sform";
  } else if (h.qform_code > 0) {
    m = &h.qto_xyz;
    which = "qform";
  }
  if (m == nullptr) {
    return;
  }
  const glm::dvec3 rasToLps{-1.0, -1.0, 1.0};
  glm::dmat3 dirs{1.0};
  for (int a = 0; a < 3; ++a) {
    const glm::dvec3 c(m->m[0][a], m->m[1][a], m->m[2][a]);
    const double len = glm::length(c);
    if (!(len > 0.0) || !std::isfinite(len)) {
      v.orientation =
          std::string("none: NIfTI ") + which + " axis " + std::to_string(a) + " has no direction";
      return;
    }
    dirs[a] = c / len * rasToLps;
  }
  v.directions = dirs;
  v.origin = glm::dvec3(m->m[0][3], m->m[1][3], m->m[2][3]) * rasToLps;
  v.oriented = true;
  v.orientation = std::string("RAS->LPS from NIfTI ") + which;
}

/// Checks the header's vox_offset before nifticlib converts it to an integer (Inf or 1e30 there
/// is undefined behaviour): the first 540 bytes, through zlib (plain or gzip).
void checkNiftiVoxOffset(const std::string& path) {
  gzFile f = gzopen(path.c_str(), "rb");
  if (f == nullptr) {
    return;  // nifticlib says why
  }
  unsigned char hdr[540] = {};
  const int n = gzread(f, hdr, sizeof hdr);
  gzclose(f);
  if (n < 348) {
    return;
  }
  std::int32_t sizeofHdr = 0;
  std::memcpy(&sizeofHdr, hdr, 4);
  const bool swapped = sizeofHdr != 348 && sizeofHdr != 540;
  auto get = [&](int at, int width) {
    unsigned char b[8] = {};
    std::memcpy(b, hdr + at, static_cast<std::size_t>(width));
    if (swapped) {
      std::reverse(b, b + width);
    }
    if (width == 4) {
      float v = 0;
      std::memcpy(&v, b, 4);
      return static_cast<double>(v);
    }
    double v = 0;
    std::memcpy(&v, b, 8);
    return v;
  };
  const bool two = sizeofHdr == 540 || sizeofHdr == 0x1c020000;
  if (two && n < 540) {
    return;
  }
  const double offset = two ? get(168, 8) : get(108, 4);
  if (!std::isfinite(offset) || offset < 0.0 || offset > 1e15) {
    throw InputError(path + ": vox_offset: " + numberText(offset) + " is not a byte offset");
  }
}

/// The volume's voxel type for NIfTI's datatype; `convert`: the voxels are converted to it
/// (int8 to int16; int32, uint32 and float64 to float32).
VoxelType niftiVoxelType(const nifti_image& h, const std::string& path, bool& convert) {
  switch (h.datatype) {
    case DT_UINT8:
      return VoxelType::UInt8;
    case DT_INT16:
      return VoxelType::Int16;
    case DT_UINT16:
      return VoxelType::UInt16;
    case DT_FLOAT32:
      return VoxelType::Float32;
    case DT_INT8:
      convert = true;
      return VoxelType::Int16;
    case DT_INT32:
    case DT_UINT32:
    case DT_FLOAT64:
      convert = true;
      return VoxelType::Float32;
    default:
      throw InputError(path + ": datatype: " + std::string(nifti_datatype_string(h.datatype)) +
                       " is not supported (scalar integer or float volumes only)");
  }
}

/// The channels of a NIfTI volume: dim[5], a vector's components (intent vector), one whole
/// volume after another; 1 without. Throws InputError over kMaxChannels.
int niftiChannels(const nifti_image& h, const std::string& path) {
  if (!(h.ndim >= 5 && h.dim[4] <= 1 && h.dim[5] > 1)) {
    return 1;
  }
  if (h.dim[5] > kMaxChannels) {
    throw InputError(path + ": dim[5] = " + std::to_string(h.dim[5]) + " channels: at most " +
                     std::to_string(kMaxChannels) + " are supported");
  }
  return static_cast<int>(h.dim[5]);
}

/// The time steps of a NIfTI volume (dim[4]; 1 without), after checking that no other axis
/// beyond the three of space is in use but dim[5]'s channels of a single volume.
long long niftiSteps(const nifti_image& h, int channelCount, const std::string& path) {
  const long long steps = h.ndim >= 4 && h.dim[4] > 1 ? h.dim[4] : 1;
  if (steps > kMaxTimeSteps) {
    throw InputError(path + ": dim[4] = " + std::to_string(steps) + " time steps: at most " +
                     std::to_string(kMaxTimeSteps));
  }
  for (int d = 4; d <= std::min<int64_t>(h.ndim, 7); ++d) {
    if (h.dim[d] > 1 && !(d == 5 && channelCount > 1) && !(d == 4 && channelCount == 1)) {
      throw InputError(
          path + ": dim[" + std::to_string(d) + "] = " + std::to_string(h.dim[d]) +
          ": not supported (expected a 3D volume, a time series on dim[4] or channels on "
          "dim[5], not both)");
    }
  }
  return steps;
}

/// `v` (its data every step, one after the other, or the channels of one) as its steps, each
/// with its channels split and its range set.
std::vector<Volume> splitNiftiSteps(Volume v, int channelCount, long long steps,
                                    const std::string& path) {
  std::vector<Volume> out;
  if (channelCount > 1) {
    const std::vector<std::uint8_t> planar = std::move(v.data);
    splitChannels(v, planar, channelCount, ChannelLayout::Planar, path);
    out.push_back(std::move(v));
    return out;
  }
  if (steps == 1) {
    v.updateRange();
    out.push_back(std::move(v));
    return out;
  }
  const std::vector<std::uint8_t> all = std::move(v.data);
  const std::size_t bytes = v.byteSize();
  for (long long t = 0; t < steps; ++t) {
    Volume step = v;
    const auto at = all.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(t) * bytes);
    step.data.assign(at, at + static_cast<std::ptrdiff_t>(bytes));
    step.source = path + " step " + std::to_string(t);
    step.updateRange();
    out.push_back(std::move(step));
  }
  return out;
}

/// Every time step of a NIfTI file (dim[4]; one for a 3D volume), each with its range.
std::vector<Volume> readNiftiSteps(const std::string& path, LoadControl* control) {
  reportProgress(control, 0.0);
  checkNiftiVoxOffset(path);
  // Header first: sizes are checked before nifticlib allocates the data.
  std::unique_ptr<nifti_image, void (*)(nifti_image*)> header(nifti_image_read(path.c_str(), 0),
                                                              nifti_image_free);
  if (!header) {
    throw InputError(path + ": not a readable NIfTI-1/2 file (bad header, or not NIfTI)");
  }
  const nifti_image& h = *header;
  if (h.ndim < 3 && h.ndim != 2) {
    throw InputError(path + ": dim[0]: " + std::to_string(h.ndim) +
                     " dimensions; expected a 3D volume");
  }
  const int channelCount = niftiChannels(h, path);
  const long long steps = niftiSteps(h, channelCount, path);
  const std::array<long long, 3> dims{h.nx, h.ny, std::max<long long>(h.nz, 1)};
  bool convert = false;
  const VoxelType type = niftiVoxelType(h, path, convert);
  const std::size_t stepBytes = checkedVolumeBytes(
      dims, static_cast<std::size_t>(h.nbyper) * static_cast<std::size_t>(channelCount), path);
  if (stepBytes > kMaxVolumeBytes / static_cast<std::size_t>(steps)) {
    throw InputError(path + ": " + std::to_string(steps) + " time steps of " +
                     std::to_string(stepBytes) + " bytes: more than TF Studio holds (" +
                     std::to_string(kMaxVolumeBytes >> 30) +
                     " GiB); write the series as a folder of volumes");
  }
  const std::size_t srcBytes = stepBytes * static_cast<std::size_t>(steps);
  if (!fs::path(path).string().ends_with(".gz")) {
    std::error_code ec;
    const auto size = fs::file_size(h.iname ? h.iname : path, ec);
    if (!ec && size < static_cast<std::uintmax_t>(h.iname_offset) + srcBytes) {
      throw InputError(path + ": truncated data: " + std::to_string(dims[0]) + "x" +
                       std::to_string(dims[1]) + "x" + std::to_string(dims[2]) + " voxels need " +
                       std::to_string(srcBytes) + " bytes after offset " +
                       std::to_string(h.iname_offset) + ", the file has " + std::to_string(size));
    }
  }
  if (h.iname != nullptr && !fs::exists(h.iname)) {
    throw InputError(path + ": its data file " + std::string(h.iname) +
                     " is missing (a .hdr needs the .img beside it)");
  }
  reportProgress(control, 0.05);
  Volume v;
  // An uncompressed file is read straight into the volume's storage: one copy of the voxels, not
  // nifticlib's and ours. (nifti_read_collapsed_image would read into a caller's buffer, but frees
  // it on a short read.) A .nii.gz goes through nifticlib's inflate.
  const bool direct = !convert && !fs::path(path).string().ends_with(".gz");
  if (direct) {
    const std::string dataPath = h.iname != nullptr ? h.iname : path;
    std::ifstream in(dataPath, std::ios::binary);
    if (!in) {
      throw InputError(dataPath + ": cannot open the voxel data");
    }
    v.data.resize(srcBytes);
    readExactly(in, v.data.data(), srcBytes, dataPath, static_cast<std::size_t>(h.iname_offset),
                control);
    if (h.byteorder != nifti_short_order()) {
      swapBytes(v.data, static_cast<std::size_t>(h.nbyper));
    }
  } else if (nifti_image_load(header.get()) != 0 || h.data == nullptr) {
    throw InputError(path + ": cannot read the voxel data (truncated or corrupt file)");
  }
  reportProgress(control, 0.9);
  v.source = path;
  v.dims = {static_cast<int>(dims[0]), static_cast<int>(dims[1]), static_cast<int>(dims[2])};
  v.type = type;
  v.spacing = {h.dx > 0 ? h.dx : 1.0, h.dy > 0 ? h.dy : 1.0, h.dz > 0 ? h.dz : 1.0};
  readNiftiOrientation(h, v);
  // scl_slope = 0 means "no scaling" in the NIfTI standard.
  if (std::isfinite(h.scl_slope) && h.scl_slope != 0.0) {
    if (std::abs(h.scl_slope) > 1e30 || std::abs(h.scl_inter) > 1e30) {
      throw InputError(path + ": scl_slope " + numberText(h.scl_slope) + " / scl_inter " +
                       numberText(h.scl_inter) + " are out of range (|value| <= 1e30)");
    }
    v.slope = h.scl_slope;
    v.intercept = std::isfinite(h.scl_inter) ? h.scl_inter : 0.0;
  }
  const auto* src = static_cast<const std::uint8_t*>(h.data);
  const std::size_t count =
      v.voxelCount() * static_cast<std::size_t>(channelCount) * static_cast<std::size_t>(steps);
  if (direct) {
    // Read above.
  } else if (!convert) {
    v.data.assign(src, src + count * voxelSize(type));
  } else if (h.datatype == DT_INT8) {
    convertVoxels<std::int8_t>(src, count, v);
  } else if (h.datatype == DT_INT32) {
    convertVoxels<std::int32_t>(src, count, v);
  } else if (h.datatype == DT_UINT32) {
    convertVoxels<std::uint32_t>(src, count, v);
  } else {
    convertVoxels<double>(src, count, v);
  }
  std::vector<Volume> out = splitNiftiSteps(std::move(v), channelCount, steps, path);
  reportProgress(control, 1.0);
  return out;
}

}  // namespace

Volume loadNifti(const std::string& path, LoadControl* control) {
  std::vector<Volume> steps = readNiftiSteps(path, control);
  Volume v = std::move(steps.front());
  if (steps.size() > 1) {
    v.source = path;
  }
  detail::noteFirstStep(v, path, steps.size(), "steps");
  return v;
}

std::vector<Volume> loadNiftiSteps(const std::string& path, LoadControl* control) {
  return readNiftiSteps(path, control);
}

}  // namespace tfs
