// The orientation marker's axes follow docs/contract.md §2: in the anterior view patient Left
// points right, Superior up and Anterior at the viewer; in the left view Anterior points left.
#include <gtest/gtest.h>

#include <string>

#include "ui/orientation_marker.h"
#include "ui/settings_panel.h"

namespace tfs::ui {
namespace {

const MarkerAxis& find(const std::array<MarkerAxis, 6>& axes, const std::string& label) {
  for (const auto& a : axes) {
    if (label == a.label) {
      return a;
    }
  }
  ADD_FAILURE() << "no axis " << label;
  return axes[0];
}

TEST(OrientationMarker, AnteriorAndLeftViews) {
  Camera cam;
  cam.azimuth = 0.0;
  cam.elevation = 0.0;
  auto axes = markerAxes(cam, true);
  EXPECT_NEAR(find(axes, "L").dx, 1.0f, 1e-6f);   // patient left on the image's right
  EXPECT_NEAR(find(axes, "S").dy, -1.0f, 1e-6f);  // superior up (screen y grows down)
  EXPECT_NEAR(find(axes, "A").depth, 1.0f, 1e-6f);
  EXPECT_NEAR(find(axes, "R").dx, -1.0f, 1e-6f);
  cam.azimuth = 90.0;  // the eye at the patient's left: anterior points to the image's left
  axes = markerAxes(cam, true);
  EXPECT_NEAR(find(axes, "A").dx, -1.0f, 1e-6f);
  EXPECT_NEAR(find(axes, "L").depth, 1.0f, 1e-6f);
  const auto voxel = markerAxes(cam, false);
  EXPECT_NEAR(find(voxel, "+x").depth, 1.0f, 1e-6f);
}

}  // namespace
}  // namespace tfs::ui

namespace tfs::ui {
namespace {

// The crop planes are named by the patient's axes on an oriented volume, from the voxel axis's
// low end to its high end (Slicer's R-L, A-P, S-I).
TEST(CropPlanes, AreNamedByThePatientsAxes) {
  const auto identity = patientPlaneNames(glm::dmat3(1.0));
  EXPECT_EQ(identity[0], "R-L planes");
  EXPECT_EQ(identity[1], "I-S planes");
  EXPECT_EQ(identity[2], "P-A planes");
  // An axial scan as DICOM stores it: i to the patient's left, j to the back, k up.
  const glm::dmat3 axial(glm::dvec3(1, 0, 0), glm::dvec3(0, 0, -1), glm::dvec3(0, 1, 0));
  const auto names = patientPlaneNames(axial);
  EXPECT_EQ(names[0], "R-L planes");
  EXPECT_EQ(names[1], "A-P planes");
  EXPECT_EQ(names[2], "I-S planes");
}

}  // namespace
}  // namespace tfs::ui
