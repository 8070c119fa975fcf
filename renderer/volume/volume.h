// The volume model: a dense scalar grid at its native voxel type, with spacing and value semantics.
// No GL here; the ray caster uploads it.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace tfs {

enum class VoxelType { UInt8, Int16, UInt16, Float32 };

/// Bytes per voxel of `type`.
std::size_t voxelSize(VoxelType type);
/// "uint8", "int16", "uint16", "float32".
const char* voxelTypeName(VoxelType type);
/// Parses the names above; returns false on anything else.
bool parseVoxelType(const std::string& name, VoxelType& out);

/// An id no other volume object holds: every construction, copy and assignment takes a new one.
/// What caches of uploaded volumes key on (an address can be reused by the next volume).
class VolumeId {
 public:
  VolumeId() : value_(next()) {}
  VolumeId(const VolumeId& /*other*/) : value_(next()) {}
  VolumeId(VolumeId&& /*other*/) noexcept : value_(next()) {}
  VolumeId& operator=(const VolumeId& /*other*/) {
    value_ = next();
    return *this;
  }
  VolumeId& operator=(VolumeId&& /*other*/) noexcept {
    value_ = next();
    return *this;
  }
  ~VolumeId() = default;
  std::uint64_t value() const { return value_; }

 private:
  static std::uint64_t next();
  std::uint64_t value_;
};

/// A scalar volume, x fastest, then y, then z, little-endian in memory as the host (x86) is.
/// Data values (what transfer functions see) are stored * slope + intercept; for most files slope =
/// 1, intercept = 0, and for a CT they turn stored integers into Hounsfield units.
struct Volume {
  std::array<int, 3> dims{0, 0, 0};
  glm::dvec3 spacing{1.0, 1.0, 1.0};
  VoxelType type = VoxelType::UInt8;
  double slope = 1.0;
  double intercept = 0.0;
  std::vector<std::uint8_t> data;
  std::string
      source;  ///< where it came from (file path or synthetic spec), for messages and titles
  std::string modality;  ///< what the file says it is ("CT", "MR", ...); empty when it does not
  /// What the loader skipped or assumed, one line each ("FILE: skipped, ..."); shown to the user.
  std::vector<std::string> warnings;
  /// This object's id; changed() gives it a new one after its voxels are edited in place.
  VolumeId id;
  void changed() { id = VolumeId{}; }

  std::size_t voxelCount() const {
    return static_cast<std::size_t>(dims[0]) * static_cast<std::size_t>(dims[1]) *
           static_cast<std::size_t>(dims[2]);
  }
  std::size_t byteSize() const { return voxelCount() * voxelSize(type); }
  /// Physical size of the box: dims * spacing.
  glm::dvec3 extent() const;
  /// Smallest spacing: the length of one "voxel" when step sizes are given in voxels.
  double voxelLength() const;
  /// Stored value (before slope/intercept) of voxel (x, y, z) as double.
  double stored(int x, int y, int z) const;
  /// Data value of voxel (x, y, z): stored * slope + intercept.
  double value(int x, int y, int z) const { return stored(x, y, z) * slope + intercept; }
  /// Minimum and maximum data value over all voxels; loaders set it with updateRange().
  std::array<double, 2> range{0.0, 0.0};
  /// Recomputes `range` from the data.
  void updateRange();

  /// Patient orientation (docs/contract.md §2), when the file gives one: the unit directions of the
  /// voxel axes i, j, k in patient LPS millimetres (columns) and the position of voxel (0,0,0).
  /// Without one: identity, and the box keeps the voxel-axis frame (i right, j up, k toward the
  /// viewer), so every closed form stands.
  bool oriented = false;
  glm::dmat3 directions{1.0};
  glm::dvec3 origin{0.0};
  /// Where the orientation came from, for the info line: "LPS from DICOM", "RAS->LPS from NIfTI
  /// sform", "none: voxel axes".
  std::string orientation = "none: voxel axes";
  /// The rotation (or reflection, for a left-handed voxel frame) from the box's axes to the
  /// display frame (x = patient Left, y = Superior, z = Anterior); identity when not oriented.
  glm::dmat3 boxToDisplay() const;

  /// Channels 1 on of a multi-channel volume (docs/model.md, Channels): scalar volumes on this
  /// volume's grid (its dims, spacing and orientation), each with its own voxel type, slope,
  /// range and name; this volume is channel 0. A volume joined from another file (a fused
  /// channel) keeps its own grid in the same space (textureToTexture). Empty for a scalar volume.
  std::vector<Volume> channels;
  /// What the file calls this channel ("channel 0" when it says nothing).
  std::string channelName;
  /// This volume's grid, placement, type and value semantics without its voxels or channels.
  Volume withoutVoxels() const;
  int channelCount() const { return 1 + static_cast<int>(channels.size()); }
  /// Channel k (0 = this volume), 0 <= k < channelCount().
  const Volume& channel(int k) const {
    return k == 0 ? *this : channels[static_cast<std::size_t>(k - 1)];
  }
};

/// Whether a and b lie on one grid: the same dims, spacing, orientation and origin.
bool sameGrid(const Volume& a, const Volume& b);
/// The affine map from `from`'s texture coordinates to `to`'s, where both lie in one space
/// (docs/contract.md §11): oriented volumes meet in patient LPS (each through its origin, spacing
/// and directions); unoriented ones are each centred at the origin, so equal physical extents
/// coincide. Throws InputError naming both when one is oriented and the other not.
glm::dmat4 textureToTexture(const Volume& from, const Volume& to);

/// The most channels a volume may carry (one ray samples them all in one pass).
inline constexpr int kMaxChannels = 4;

/// How the channels of a file lie: interleaved (channels fastest: NRRD, TIFF's RGB) or planar
/// (one whole volume after the other: NIfTI's dim[5], NumPy with a leading channel axis).
enum class ChannelLayout { Interleaved, Planar };
/// Splits `data` (`count` channels laid out as `layout` says, each voxel voxelSize(v.type) bytes)
/// into `v`'s channels: channel 0 into v.data, the others into v.channels on v's grid, each with
/// v's type, slope and intercept, its range computed, named "channel K". Throws InputError
/// naming `path` when count is not 1..kMaxChannels or the data's size does not match.
void splitChannels(Volume& v, const std::vector<std::uint8_t>& data, int count,
                   ChannelLayout layout, const std::string& path);

/// Trilinear, cell-centred, clamp-to-edge sample of the data value at texture coordinate tc in
/// [0,1]^3 (docs/contract.md §1 Sampling), in double, as the ray caster's exact filtering does it:
/// NaN when any of the cell's eight voxels is not finite (such samples render transparent).
double sampleTrilinear(const Volume& volume, const glm::dvec3& tc);

/// The gradient at tc as the ray caster takes it (docs/contract.md §6): central differences of the
/// trilinear field one voxel either side along each axis, in data units per millimetre. Its
/// length is the g of the 2D classification.
glm::dvec3 sampleGradient(const Volume& volume, const glm::dvec3& tc);

/// Counts of voxels by (value, gradient magnitude): `nv` value bins over the volume's range, `ng`
/// gradient bins over [0, gHi] (per mm), v fastest. The canvas of the 2D TF editor shows it:
/// boundaries between materials make arches (Kindlmann & Durkin 1998).
struct JointHistogram {
  double lo = 0.0;
  double hi = 1.0;
  double gHi = 1.0;
  int nv = 0;
  int ng = 0;
  std::vector<std::uint64_t> counts;
  std::uint64_t maxCount() const;
};
/// Each voxel's g from its central differences (neighbours clamped to the volume).
JointHistogram computeJointHistogram(const Volume& volume, int valueBins, int gradientBins,
                                     double gradientHi);

/// Counts of data values in `bins` equal bins over [lo, hi] (the volume's range when lo >= hi).
struct Histogram {
  double lo = 0.0;
  double hi = 1.0;
  std::vector<std::uint64_t> counts;
  std::uint64_t maxCount() const;
};
Histogram computeHistogram(const Volume& volume, int bins, double lo = 0.0, double hi = 0.0);

}  // namespace tfs
