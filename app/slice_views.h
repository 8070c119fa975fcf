// The four-view layout's controller (docs/contract.md §9): whether the slices show, the cursor
// (a voxel) the three planes go through, the grey window (from the TF's visible span, a CT window,
// or a right-drag), the panes' rectangles, and what each pane's image depends on. It knows nothing
// of windows or GL: App draws the panes and makes their textures, and tests drive it without a
// display.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "app/document.h"
#include "app/view_rect.h"

namespace tfs::app {

class SliceViews {
 public:
  bool fourViews = false;  ///< the 3D view and the three slices (else the 3D view alone)
  bool grey = false;       ///< the slices through a grey window, not the TF's colours
  std::array<int, 3> cursor{-1, -1, -1};
  /// A label map over the slices: how strongly each label's colour fills its voxels (0: outline
  /// only, as Slicer's outline mode), and whether its boundary is drawn in its full colour.
  double labelFill = 0.5;
  bool labelOutline = true;
  /// The panes' rectangles, axial, coronal and sagittal (set by `layout`).
  std::array<ViewRect, 3> panes;

  /// With the four views: the 3D view takes the top-left quarter of `all`, the slices the others
  /// (`panes`). Returns the 3D view's rectangle (`all` without them).
  ViewRect layout(const ViewRect& all);

  double windowCentre() const { return centre_; }
  double windowWidth() const { return width_; }
  bool windowSet() const { return windowSet_; }
  /// Grey on or off; it starts again from the TF's span as it is when it shows.
  void toggleGrey();
  /// Grey from the TF's visible span, taken at the next `ensureWindow`.
  void windowFromTf();
  /// Grey through the window `width` x `level` (a CT window).
  void setWindow(double width, double level);
  /// A new volume: a grey window starts again from its own values.
  void forgetWindow() { windowSet_ = false; }
  /// Grey with no window yet: the TF's visible span on the volume; true when it set one.
  bool ensureWindow(const Document& doc);

  /// The cursor within `dims` (else the volume's centre voxel).
  void keepCursorInside(const std::array<int, 3>& dims);
  /// Steps the cursor along `axis` by `step` slices, within [0, count).
  void stepCursor(int axis, int step, int count);

  /// A right-press at (x, y) in ImGui coordinates: the window drag begins when grey is on and
  /// the point lies in a pane. True when it began.
  bool beginWindowDrag(float x, float y);
  bool windowDragging() const { return drag_.pane >= 0; }
  /// The drag at (x, y): right moves the width, up the level, at windowDragRate's rate for the
  /// window it began with (`fine`: Shift held) over the data's `range`.
  void dragWindowTo(float x, float y, double range, bool fine);
  void endWindowDrag() { drag_.pane = -1; }

  /// What pane `p`'s image at slice `index` depends on, as text: cheap to build and compare
  /// once a frame; `labelsVersion` stands for the label table.
  std::string paneKey(const Document& doc, int p, int index, std::uint64_t labelsVersion) const;

 private:
  bool windowSet_ = false;  ///< the window holds values (else taken from the TF when grey shows)
  double centre_ = 0.0;
  double width_ = 1.0;
  struct Drag {
    int pane = -1;  ///< -1: none
    float x = 0.0f;
    float y = 0.0f;
    double centre = 0.0;
    double width = 1.0;
  } drag_;
};

}  // namespace tfs::app
