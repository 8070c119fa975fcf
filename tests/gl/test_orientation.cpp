// Patient orientation (docs/contract.md §2): an oriented box renders as it lies, rays sampled in
// the box's own frame. A rotated homogeneous slab keeps the closed form at any step and order, and
// phantoms with a bright marker at the patient's left-anterior-superior corner show it where
// the anterior view puts it: patient left on the image's right, superior at the top.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string_view>

#include "gl_test_support.h"
#include "renderer/formats/volume/volume_loader.h"
#include "renderer/render/camera.h"
#include "renderer/volume/synthetic.h"
#include "tests/support/dicom_writer.h"
#include "tests/support/phantom.h"

namespace tfs::test {
namespace {

namespace fs = std::filesystem;

fs::path scratch() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  fs::path dir = fs::path(TFS_TEST_OUTPUT_DIR) / "orientation" / info->name();
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

glm::dmat3 rotation(double degrees, glm::dvec3 axis) {
  return glm::dmat3(glm::rotate(glm::dmat4(1.0), glm::radians(degrees), glm::normalize(axis)));
}

class Orientation : public GlTest {
 protected:
  /// Where the bright voxels land in an anterior, orthographic view: the centroid of the pixels
  /// with alpha > 0.5, x to the right and y up, in [0, 1].
  static glm::dvec2 markerInAnteriorView(const Volume& v) { return markerInView(v, "anterior"); }

  /// Where the marker's visible pixels centre in the named view (x right, y up, in [0, 1]).
  static glm::dvec2 markerInView(const Volume& v, std::string_view view) {
    TransferFunction tf;
    tf.color = {{0.0, {1.0, 1.0, 1.0}}};
    tf.opacity = {{0.0, 0.0}, {0.5, 0.0}, {0.6, 1.0}};
    Camera cam;
    cam.projection = Projection::Orthographic;
    for (const NamedView& n : kNamedViews) {
      if (n.name == view) {
        lookFrom(cam, n);
      }
    }
    RenderSettings s;
    constexpr int kSize = 64;
    const Image img = render(v, tf, s, cam, kSize, kSize);  // uploads: each has its own source
    glm::dvec2 sum{0.0};
    int n = 0;
    for (int j = 0; j < kSize; ++j) {
      for (int i = 0; i < kSize; ++i) {
        if (img.at(i, j, 3) > 0.5f) {
          sum += glm::dvec2((i + 0.5) / kSize, (j + 0.5) / kSize);
          ++n;
        }
      }
    }
    EXPECT_GT(n, 0) << "the marker is not visible";
    return n > 0 ? sum / static_cast<double>(n) : glm::dvec2(0.5);
  }
};

TEST_F(Orientation, RotatedSlabKeepsTheClosedForm) {
  Volume box = makeSynthetic("synthetic:constant:6,4,10:1");
  box.oriented = true;
  box.directions = rotation(37.0, {1.0, 2.0, 3.0});
  const glm::dmat3 r = box.boxToDisplay();
  TransferFunction tf;
  tf.color = {{0.0, {1.0, 0.5, 0.25}}};
  tf.opacity = {{0.0, 0.1}};
  Camera cam;
  cam.projection = Projection::Orthographic;
  for (const auto& [az, el] : {std::pair{0.0, 0.0}, {30.0, 20.0}, {-70.0, 55.0}}) {
    cam.azimuth = az;
    cam.elevation = el;
    // The centre ray passes through the box centre: its chord is 2 min_a (e_a / 2) / |d_a| with d
    // the view direction in the box's frame.
    const CameraFrame frame = inBoxFrame(resolveCamera(cam, box.extent(), 33, 33), r);
    double chord = 1e30;
    for (int a = 0; a < 3; ++a) {
      if (std::abs(frame.forward[a]) > 1e-12) {
        chord = std::min(chord, box.extent()[a] / std::abs(frame.forward[a]));
      }
    }
    const double alpha = 1.0 - std::pow(0.9, chord);  // spacing 1: one voxel is one unit
    for (double step : {0.3, 0.5, 1.0, 1.7}) {
      for (Compositing order : {Compositing::FrontToBack, Compositing::BackToFront}) {
        RenderSettings s;
        s.step = step;
        s.compositing = order;
        s.earlyTermination = false;
        const Image img = render(box, tf, s, cam, 33, 33);
        EXPECT_NEAR(img.at(16, 16, 3), alpha, 1e-4) << az << "," << el << " step " << step;
        EXPECT_NEAR(img.at(16, 16, 0), alpha, 1e-4);
        EXPECT_NEAR(img.at(16, 16, 1), 0.5 * alpha, 1e-4);
      }
    }
  }
}

std::string vec(const glm::dvec3& v) {
  return "(" + std::to_string(v.x) + "," + std::to_string(v.y) + "," + std::to_string(v.z) + ")";
}

void expectUpperRight(const glm::dvec2& m, const std::string& what) {
  EXPECT_GT(m.x, 0.6) << what << ": patient left must be on the image's right";
  EXPECT_GT(m.y, 0.6) << what << ": superior must be at the top";
}

TEST_F(Orientation, NrrdPhantomsLandWhereTheAnteriorViewPutsThem) {
  struct Case {
    const char* name;
    const char* space;
    glm::dmat3 dirs;  ///< in the file's space
    glm::dvec3 toLps;
  };
  const glm::dmat3 oblique = rotation(30.0, {0.0, 0.0, 1.0});
  const Case cases[] = {
      {"lps", "left-posterior-superior", glm::dmat3(1.0), {1, 1, 1}},
      {"ras", "right-anterior-superior", glm::dmat3(1.0), {-1, -1, 1}},
      {"flipped-k",
       "left-posterior-superior",
       glm::dmat3(glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, -1)),
       {1, 1, 1}},
      {"oblique", "left-posterior-superior", oblique, {1, 1, 1}},
  };
  for (const Case& c : cases) {
    glm::dmat3 lps;
    for (int a = 0; a < 3; ++a) {
      lps[a] = c.dirs[a] * c.toLps;
    }
    const fs::path file = scratch() / (std::string(c.name) + ".nrrd");
    std::ofstream out(file, std::ios::binary);
    out << "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 8 8 8\nencoding: raw\nspace: " << c.space
        << "\nspace directions: " << vec(c.dirs[0]) << " " << vec(c.dirs[1]) << " "
        << vec(c.dirs[2]) << "\nspace origin: (0,0,0)\n\n"
        << phantomBytes(lasCorner(lps));
    out.close();
    const Volume v = loadVolume(file.string());
    EXPECT_TRUE(v.oriented) << c.name;
    expectUpperRight(markerInAnteriorView(v), std::string(c.name) + " (" + v.orientation + ")");
  }
}

// Slicer's convention (CTK's lookFromAxis): anterior at the top of both the superior and the
// inferior view; seen from above, the patient's left is on the image's left, from below on its
// right.
TEST_F(Orientation, SuperiorAndInferiorViewsPutAnteriorAtTheTop) {
  const fs::path file = scratch() / "las.nrrd";
  std::ofstream out(file, std::ios::binary);
  out << "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 8 8 8\nencoding: raw\n"
         "space: left-posterior-superior\nspace directions: (1,0,0) (0,1,0) (0,0,1)\n"
         "space origin: (0,0,0)\n\n"
      << phantomBytes(lasCorner(glm::dmat3(1.0)));
  out.close();
  const Volume v = loadVolume(file.string());
  const glm::dvec2 sup = markerInView(v, "superior");
  EXPECT_GT(sup.y, 0.6) << "superior view: anterior must be at the top";
  EXPECT_LT(sup.x, 0.4) << "superior view: patient left must be on the image's left";
  const glm::dvec2 inf = markerInView(v, "inferior");
  EXPECT_GT(inf.y, 0.6) << "inferior view: anterior must be at the top";
  EXPECT_GT(inf.x, 0.6) << "inferior view: patient left must be on the image's right";
}

TEST_F(Orientation, NiftiPhantomsLandWhereTheAnteriorViewPutsThem) {
  const fs::path dir = scratch();
  const Volume s = loadVolume(writeNifti(dir / "sform.nii", true, glm::dmat3(1.0)).string());
  EXPECT_EQ(s.orientation, "RAS->LPS from NIfTI sform");
  expectUpperRight(markerInAnteriorView(s), "sform identity");
  const Volume q = loadVolume(writeNifti(dir / "qform.nii", false, glm::dmat3(1.0)).string());
  EXPECT_EQ(q.orientation, "RAS->LPS from NIfTI qform");
  expectUpperRight(markerInAnteriorView(q), "qform identity");
  const glm::dmat3 flipped(glm::dvec3(-1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 1));
  const Volume f = loadVolume(writeNifti(dir / "flipped.nii", true, flipped).string());
  expectUpperRight(markerInAnteriorView(f), "sform with a flipped i axis");
  const Volume o =
      loadVolume(writeNifti(dir / "oblique.nii", true, rotation(25.0, {1, 0, 0})).string());
  expectUpperRight(markerInAnteriorView(o), "oblique sform");
}

TEST_F(Orientation, VolumesWithoutOrientationKeepTheVoxelFrame) {
  const Volume v = makeSynthetic("synthetic:sphere:8");
  EXPECT_FALSE(v.oriented);
  EXPECT_EQ(v.orientation, "none: voxel axes");
  const glm::dmat3 r = v.boxToDisplay();
  for (int a = 0; a < 3; ++a) {
    EXPECT_EQ(r[a], glm::dmat3(1.0)[a]);
  }
}

}  // namespace
}  // namespace tfs::test

namespace tfs::test {
namespace {

TEST_F(Orientation, DicomPhantomsLandWhereTheAnteriorViewPutsThem) {
  struct Case {
    const char* name;
    glm::dvec3 row, col;
  };
  const double c = std::cos(glm::radians(20.0));
  const double s = std::sin(glm::radians(20.0));
  const Case cases[] = {
      {"axial", {1, 0, 0}, {0, 1, 0}},     // i -> L, j -> P, k -> S
      {"coronal", {1, 0, 0}, {0, 0, -1}},  // i -> L, j -> I, k -> P... (row x col)
      {"flipped", {-1, 0, 0}, {0, 1, 0}},  // i -> R
      {"oblique", {c, s, 0}, {-s, c, 0}},  // rotated 20 degrees about S
  };
  for (const Case& k : cases) {
    const fs::path dir = scratch() / k.name;
    fs::create_directories(dir);
    const glm::dvec3 normal = glm::cross(k.row, k.col);
    const glm::dmat3 lps(k.row, k.col, normal);
    const std::string data = phantomBytes(lasCorner(lps));
    // Files named against their order along the normal: the loader sorts by position.
    for (int z = 0; z < 8; ++z) {
      const std::string slice = data.substr(static_cast<std::size_t>(z) * 64, 64);
      DicomSliceSpec spec;
      spec.position = normal * double(z);
      spec.row = k.row;
      spec.col = k.col;
      ASSERT_TRUE(writeDicomSlice(dir / ("slice" + std::to_string(7 - z) + ".dcm"), spec, slice));
    }
    const Volume v = loadVolume(dir.string());
    EXPECT_EQ(v.orientation, "LPS from DICOM") << k.name;
    expectUpperRight(markerInAnteriorView(v), std::string("DICOM ") + k.name);
  }
}

}  // namespace
}  // namespace tfs::test

namespace tfs::test {
namespace {

TEST_F(Orientation, MetaImagePhantomsLandWhereTheAnteriorViewPutsThem) {
  const double c = std::cos(glm::radians(20.0));
  const double s = std::sin(glm::radians(20.0));
  struct Case {
    const char* name;
    glm::dmat3 dirs;  ///< LPS, one column per voxel axis (TransformMatrix's triples)
  };
  const Case cases[] = {
      {"identity", glm::dmat3(1.0)},
      {"flipped-j", glm::dmat3(glm::dvec3(1, 0, 0), glm::dvec3(0, -1, 0), glm::dvec3(0, 0, -1))},
      {"oblique", glm::dmat3(glm::dvec3(1, 0, 0), glm::dvec3(0, c, s), glm::dvec3(0, -s, c))},
  };
  const fs::path dir = scratch();
  for (const Case& k : cases) {
    const fs::path file = dir / (std::string(k.name) + ".mha");
    std::ofstream out(file, std::ios::binary);
    out << "ObjectType = Image\nNDims = 3\nTransformMatrix =";
    for (int a = 0; a < 3; ++a) {
      out << " " << k.dirs[a].x << " " << k.dirs[a].y << " " << k.dirs[a].z;
    }
    out << "\nOffset = 10 -20 30\nAnatomicalOrientation = RAI\nElementSpacing = 1 1 1\n"
           "DimSize = 8 8 8\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n"
        << phantomBytes(lasCorner(k.dirs));
    out.close();
    const Volume v = loadVolume(file.string());
    EXPECT_EQ(v.orientation, "LPS from MetaImage TransformMatrix") << k.name;
    EXPECT_EQ(v.origin, glm::dvec3(10, -20, 30)) << k.name;
    expectUpperRight(markerInAnteriorView(v), std::string("MetaImage ") + k.name);
  }
}

}  // namespace
}  // namespace tfs::test
