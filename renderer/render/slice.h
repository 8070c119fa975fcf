// Slices through a volume on the patient planes (docs/contract.md §9): axial seen from the feet
// (patient left on the image's right, anterior up), coronal from the front (superior up, left on
// the right), sagittal from the patient's left (superior up, anterior on the image's left).
// Volumes without orientation use the voxel frame of §2 by the same rules. A slice has one pixel
// per in-plane voxel: the voxel axes nearest to the plane's image axes, flipped as the
// orientation says. CPU only: `tfstudio slice` and the tests use it.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "renderer/render/channel_layer.h"
#include "renderer/tf/transfer_function.h"
#include "renderer/volume/labels.h"
#include "renderer/volume/volume.h"

namespace tfs {

enum class SlicePlane { Axial, Coronal, Sagittal };
inline constexpr const char* kSlicePlaneNames[] = {"axial", "coronal", "sagittal"};
/// The plane called `name`, or nullopt.
std::optional<SlicePlane> parseSlicePlane(const std::string& name);

/// How a plane's image runs over the voxel grid.
struct SliceAxes {
  int normal = 2;          ///< the voxel axis closest to the plane's normal (slices along it)
  int right = 0;           ///< the voxel axis along the image's rows, left to right
  bool rightFlip = false;  ///< its index falls from left to right
  int up = 1;              ///< the voxel axis along the image's columns, bottom to top
  bool upFlip = false;     ///< its index falls from bottom to top
  int width = 1;           ///< voxels along `right`
  int height = 1;          ///< voxels along `up`
  int count = 1;           ///< slices along `normal`
  /// The patient (or voxel-frame) side at each edge of the image: left, right, top, bottom
  /// ("R", "L", "A", "P", "S", "I"; "-x", "+x", ... without orientation).
  std::array<std::string, 4> edges;
};
SliceAxes sliceAxes(const Volume& volume, SlicePlane plane);

/// The voxel at pixel (x, y) (x right, y down from the top row) of slice `index`.
std::array<int, 3> sliceVoxel(const SliceAxes& axes, int index, int x, int y);
/// The pixel (x right, y down from the top row) that shows `voxel` in its slice (the inverse of
/// sliceVoxel in the plane; the slice is voxel[axes.normal]).
std::array<int, 2> slicePixel(const SliceAxes& axes, const std::array<int, 3>& voxel);
/// The edges of slice `index` through the box (box frame, millimetres from the centre), in the
/// order of the image's top-left, top-right, bottom-right and bottom-left corners: the plane's
/// outline as the 3D view draws it.
std::array<glm::dvec3, 4> sliceOutline(const Volume& volume, const SliceAxes& axes, int index);

/// How slice values become colours: the TF's colour with its opacity over `background`
/// (α·Ĉ + (1 − α)·background; a 2D TF sees each voxel's gradient magnitude), or grey through a
/// window (centre, width): 0 at centre − width/2, 1 at centre + width/2.
/// Labels over it (a label map on the volume's grid and its table): each shown label with a
/// colour fills its voxels with that colour at labelFill·m over the look, and its outline (voxels
/// with a 4-neighbour in the slice of another label) in the colour itself, as Slicer and ITK-SNAP
/// draw segmentations.
struct SliceLook {
  const TransferFunction* tf = nullptr;
  /// A multi-channel volume's channels (docs/contract.md §11), in place of `tf`: the visible
  /// ones' premultiplied colours α_k·Ĉ_k summed, the background behind by 1 − min(1, Σα_k),
  /// clamped to 1.
  std::vector<ChannelLayer> channels;
  double windowCentre = 0.0;
  double windowWidth = 1.0;
  glm::dvec3 background{0.0};
  const LabelMap* labels = nullptr;
  const LabelTable* labelTable = nullptr;
  double labelFill = 0.5;
  bool labelOutline = true;
};

/// Pixel (x, y)'s colour `c` with the labels of `look` over it (no change without labels).
glm::dvec3 overlayLabel(const SliceAxes& axes, int index, int x, int y, const SliceLook& look,
                        const glm::dvec3& c);

/// How far a window/level drag moves per pixel, in data units: in proportion to the window the
/// drag started from (a narrow brain window moves by a few HU a pixel, a bone window by tens),
/// with a floor of a 64th of the data's range so that a window of almost nothing can still
/// widen, over a pane `paneSize` pixels across; `fine` (Shift held) a fifth of that.
double windowDragRate(double startWidth, double dataRange, double paneSize, bool fine);

/// Slice `index` as RGBA floats, bottom row first (GL order, as writeImage takes), alpha 1.
std::vector<float> renderSlice(const Volume& volume, const SliceAxes& axes, int index,
                               const SliceLook& look);

}  // namespace tfs
