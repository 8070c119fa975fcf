// Slices on the patient planes (docs/contract.md §9): phantoms with a marker at the patient's
// left-anterior-superior corner (NRRD, NIfTI, DICOM; flipped and oblique) show it where each
// plane's convention puts it, at the pixel the affine predicts; one pixel per voxel; the window
// and the TF's colour over the background.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <fstream>

#include "renderer/core/error.h"
#include "renderer/formats/volume/volume_loader.h"
#include "renderer/render/slice.h"
#include "renderer/volume/synthetic.h"
#include "test_support.h"
#include "tests/support/dicom_writer.h"
#include "tests/support/phantom.h"

namespace tfs {
namespace {

namespace fs = std::filesystem;
using test::lasCorner;
using test::phantomBytes;

glm::dmat3 rotation(double degrees, glm::dvec3 axis) {
  return glm::dmat3(glm::rotate(glm::dmat4(1.0), glm::radians(degrees), glm::normalize(axis)));
}

std::string vec(const glm::dvec3& v) {
  return "(" + std::to_string(v.x) + "," + std::to_string(v.y) + "," + std::to_string(v.z) + ")";
}

/// The marker's pixels in the slice through it: their centroid (x right, y down), and the slice.
struct Found {
  glm::dvec2 centroid{-1.0};
  int pixels = 0;
  int index = -1;
};
Found findMarker(const Volume& v, SlicePlane plane) {
  const SliceAxes axes = sliceAxes(v, plane);
  SliceLook look;
  look.windowCentre = 127.5;
  look.windowWidth = 255.0;
  Found best;
  for (int k = 0; k < axes.count; ++k) {
    const std::vector<float> img = renderSlice(v, axes, k, look);
    Found f;
    f.index = k;
    glm::dvec2 sum{0.0};
    for (int y = 0; y < axes.height; ++y) {
      for (int x = 0; x < axes.width; ++x) {
        const float r = img[((static_cast<std::size_t>(axes.height - 1 - y)) *
                                 static_cast<std::size_t>(axes.width) +
                             static_cast<std::size_t>(x)) *
                            4];
        if (r > 0.5f) {
          sum += glm::dvec2(x, y);
          ++f.pixels;
        }
      }
    }
    if (f.pixels > best.pixels) {
      f.centroid = sum / double(f.pixels);
      best = f;
    }
  }
  return best;
}

/// Where the affine puts the marker in the plane's image (x right, y down, pixels): its centre's
/// display position against the box's, along the image's axes (§9's conventions).
glm::dvec2 predicted(const Volume& v, SlicePlane plane, glm::ivec3 corner) {
  const glm::dvec3 markerVoxel =
      glm::dvec3(corner.x == 0 ? 1.0 : 7.0, corner.y == 0 ? 1.0 : 7.0, corner.z == 0 ? 1.0 : 7.0);
  const glm::dvec3 centre(4.0);
  const glm::dvec3 d = v.boxToDisplay() * ((markerVoxel - centre) * v.spacing);
  // (right, up) in display terms for each plane, in voxel steps from the image's centre.
  glm::dvec2 ru{d.x, d.z};  // axial
  switch (plane) {
    case SlicePlane::Axial:
      break;
    case SlicePlane::Coronal:
      ru = {d.x, d.y};
      break;
    case SlicePlane::Sagittal:
      ru = {-d.z, d.y};
      break;
  }
  return {4.0 + ru.x - 0.5, 4.0 - ru.y - 0.5};
}

void expectMarker(const Volume& v, glm::ivec3 corner, bool exact, const std::string& what) {
  // Axial and coronal put the patient's left on the right; sagittal puts anterior on the left;
  // all but axial put superior at the top, axial anterior.
  const struct {
    SlicePlane plane;
    bool right;
  } planes[] = {
      {SlicePlane::Axial, true}, {SlicePlane::Coronal, true}, {SlicePlane::Sagittal, false}};
  for (const auto& p : planes) {
    const Found f = findMarker(v, p.plane);
    const std::string at = what + ", " + kSlicePlaneNames[static_cast<int>(p.plane)];
    ASSERT_GT(f.pixels, 0) << at;
    EXPECT_EQ(p.right, f.centroid.x > 4.0) << at << ": marker at x " << f.centroid.x;
    EXPECT_LT(f.centroid.y, 4.0) << at << ": marker at y " << f.centroid.y << " (top expected)";
    if (exact) {
      const glm::dvec2 want = predicted(v, p.plane, corner);
      EXPECT_NEAR(f.centroid.x, want.x, 1e-9) << at;
      EXPECT_NEAR(f.centroid.y, want.y, 1e-9) << at;
      EXPECT_EQ(f.pixels, 4) << at << ": one pixel per voxel";
    }
  }
}

TEST(Slice, NrrdPhantomsShowTheMarkerWhereEachPlanePutsIt) {
  const auto dir = test::scratchDir();
  struct Case {
    const char* name;
    const char* space;
    glm::dmat3 dirs;
    glm::dvec3 toLps;
    bool exact;
  };
  const Case cases[] = {
      {"lps", "left-posterior-superior", glm::dmat3(1.0), {1, 1, 1}, true},
      {"ras", "right-anterior-superior", glm::dmat3(1.0), {-1, -1, 1}, true},
      {"flipped-k",
       "left-posterior-superior",
       glm::dmat3(glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, -1)),
       {1, 1, 1},
       true},
      {"permuted",
       "left-posterior-superior",
       glm::dmat3(glm::dvec3(0, 0, 1), glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0)),
       {1, 1, 1},
       true},
      {"oblique", "left-posterior-superior", rotation(30.0, {0, 0, 1}), {1, 1, 1}, false},
  };
  for (const Case& c : cases) {
    glm::dmat3 lps;
    for (int a = 0; a < 3; ++a) {
      lps[a] = c.dirs[a] * c.toLps;
    }
    const glm::ivec3 corner = lasCorner(lps);
    const fs::path file = dir / (std::string(c.name) + ".nrrd");
    std::ofstream out(file, std::ios::binary);
    out << "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 8 8 8\nencoding: raw\nspace: " << c.space
        << "\nspace directions: " << vec(c.dirs[0]) << " " << vec(c.dirs[1]) << " "
        << vec(c.dirs[2]) << "\nspace origin: (0,0,0)\n\n"
        << phantomBytes(corner);
    out.close();
    const Volume v = loadVolume(file.string());
    ASSERT_TRUE(v.oriented) << c.name;
    expectMarker(v, corner, c.exact, std::string("NRRD ") + c.name);
  }
}

TEST(Slice, NiftiPhantomsShowTheMarkerWhereEachPlanePutsIt) {
  const auto dir = test::scratchDir();
  const auto load = [&](const char* name, const glm::dmat3& ras) {
    return loadVolume(test::writeNifti(dir / name, true, ras).string());
  };
  const auto cornerOf = [](const glm::dmat3& ras) {
    glm::dmat3 lps;
    for (int a = 0; a < 3; ++a) {
      lps[a] = ras[a] * glm::dvec3(-1, -1, 1);
    }
    return lasCorner(lps);
  };
  const glm::dmat3 flipped(glm::dvec3(-1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 1));
  const glm::dmat3 oblique = rotation(25.0, {1, 0, 0});
  expectMarker(load("identity.nii", glm::dmat3(1.0)), cornerOf(glm::dmat3(1.0)), true,
               "NIfTI sform identity");
  expectMarker(load("flipped.nii", flipped), cornerOf(flipped), true, "NIfTI flipped i");
  expectMarker(load("oblique.nii", oblique), cornerOf(oblique), false, "NIfTI oblique");
}

// Named for the slow label: DICOM loads run the isolated reader.
TEST(Dicom, SlicesShowThePhantomsMarkerWhereEachPlanePutsIt) {
  const double c = std::cos(glm::radians(20.0));
  const double s = std::sin(glm::radians(20.0));
  const struct {
    const char* name;
    glm::dvec3 row, col;
    bool exact;
  } cases[] = {
      {"axial", {1, 0, 0}, {0, 1, 0}, true},
      {"coronal", {1, 0, 0}, {0, 0, -1}, true},
      {"flipped", {-1, 0, 0}, {0, 1, 0}, true},
      {"oblique", {c, s, 0}, {-s, c, 0}, false},
  };
  for (const auto& k : cases) {
    const fs::path dir = test::scratchDir() / k.name;
    fs::create_directories(dir);
    const glm::dvec3 normal = glm::cross(k.row, k.col);
    const glm::dmat3 lps(k.row, k.col, normal);
    const glm::ivec3 corner = lasCorner(lps);
    const std::string data = phantomBytes(corner);
    for (int z = 0; z < 8; ++z) {
      test::DicomSliceSpec spec;
      spec.position = normal * double(z);
      spec.row = k.row;
      spec.col = k.col;
      ASSERT_TRUE(test::writeDicomSlice(dir / ("slice" + std::to_string(z) + ".dcm"), spec,
                                        data.substr(static_cast<std::size_t>(z) * 64, 64)));
    }
    const Volume v = loadVolume(dir.string());
    expectMarker(v, corner, k.exact, std::string("DICOM ") + k.name);
  }
}

TEST(Slice, WithoutOrientationTheVoxelFrameHoldsAndEachPixelIsAVoxel) {
  const Volume v = makeSynthetic("synthetic:constant:5,3,4:0");
  const SliceAxes axial = sliceAxes(v, SlicePlane::Axial);
  EXPECT_EQ(axial.normal, 1);  // y is "up" (superior) in the voxel frame
  EXPECT_EQ(axial.width, 5);
  EXPECT_EQ(axial.height, 4);
  EXPECT_EQ(axial.count, 3);
  EXPECT_EQ(axial.edges[0], "-x");
  EXPECT_EQ(axial.edges[2], "+z");
  const SliceAxes sagittal = sliceAxes(v, SlicePlane::Sagittal);
  EXPECT_EQ(sagittal.normal, 0);
  EXPECT_TRUE(sagittal.rightFlip);  // +z (toward the viewer, "anterior") on the left
  EXPECT_EQ(sliceVoxel(sagittal, 2, 0, 0), (std::array<int, 3>{2, 2, 3}));
}

TEST(Slice, TheWindowAndTheTfGiveTheirClosedForms) {
  const Volume v = makeSynthetic("synthetic:constant:2,2,2:100");
  const SliceAxes axes = sliceAxes(v, SlicePlane::Coronal);
  SliceLook look;
  look.windowCentre = 50.0;
  look.windowWidth = 200.0;  // 100 is at 3/4 of [-50, 150]
  EXPECT_FLOAT_EQ(renderSlice(v, axes, 0, look)[0], 0.75f);
  TransferFunction tf;
  tf.color = {{0.0, {1.0, 0.5, 0.0}}};
  tf.opacity = {{0.0, 0.4}};
  look.tf = &tf;
  look.background = {0.0, 0.0, 1.0};
  const std::vector<float> px = renderSlice(v, axes, 1, look);
  EXPECT_FLOAT_EQ(px[0], 0.4f);  // α·Ĉ + (1 − α)·background
  EXPECT_FLOAT_EQ(px[1], 0.2f);
  EXPECT_FLOAT_EQ(px[2], 0.6f);
  EXPECT_FLOAT_EQ(px[3], 1.0f);
  EXPECT_EQ(parseSlicePlane("sagittal"), SlicePlane::Sagittal);
  EXPECT_FALSE(parseSlicePlane("transverse").has_value());
}

// Window/level drags move in proportion to the window they start from: 100 px over a 450 px pane
// takes a CT brain window W80 to about W111 (it took it to W963 when the rate was the data's
// whole range over the pane), a bone window W2000 by some 460 HU; Shift moves a fifth as far;
// a window of nothing still widens.
TEST(Slice, AWindowDragMovesInProportionToTheWindow) {
  const double range = 4000.0;  // -1000 .. 3000 HU
  EXPECT_NEAR(80.0 + 100.0 * windowDragRate(80.0, range, 450.0, false), 111.7, 0.1);
  EXPECT_NEAR(100.0 * windowDragRate(2000.0, range, 450.0, false), 458.3, 0.1);
  EXPECT_NEAR(windowDragRate(400.0, range, 450.0, true),
              0.2 * windowDragRate(400.0, range, 450.0, false), 1e-12);
  EXPECT_GT(windowDragRate(0.0, range, 450.0, false), 0.1);
  EXPECT_LE(windowDragRate(1e9, range, 450.0, false), 2.0 * range / 450.0);
}

}  // namespace
}  // namespace tfs
