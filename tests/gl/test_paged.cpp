// A store streamed in bricks (docs/contract.md §12): at --lod full the converged image is the
// in-core render of level 0 (≤ 1e-6) with shading, either order, oriented or not; a frame never
// waits (the first draws the coarsest level); a GPU budget smaller than the view coarsens it
// and still converges within the budget.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>

#include "gl_test_support.h"
#include "renderer/formats/volume/volume_loader.h"
#include "renderer/formats/volume/zarr.h"
#include "renderer/formats/volume/zarr_write.h"
#include "renderer/gpu/paged_volume.h"

namespace tfs::test {
namespace {
namespace fs = std::filesystem;

class PagedTest : public GlTest {
 protected:
  /// `volume` as a store of 8^3 chunks (bricks of 16 cross them), under this test's folder.
  static zarr::Store storeOf(const Volume& volume, const std::string& name) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const fs::path dir = fs::path(TFS_TEST_OUTPUT_DIR) / "gl" / info->name();
    fs::remove_all(dir);
    fs::create_directories(dir);
    zarr::WriteOptions o;
    o.chunk = 8;
    zarr::writeOmeZarr(volume, (dir / name).string(), o);
    return zarr::openStore(dir / name);
  }

  struct Streamed {
    Image image;
    PagedProgress progress;
    int frames = 0;
  };
  /// Frames of the store through a caster of its own until converged (or `maxFrames`).
  static Streamed stream(const zarr::Store& store, const PagedOptions& po,
                         const TransferFunction& tf, const RenderSettings& settings,
                         const Camera& camera, int size, int maxFrames = 200) {
    PagedVolume paged(store, po);
    RayCaster caster;
    paged.attach(caster);
    gl::OffscreenTarget target(size, size);
    Streamed s;
    for (;;) {
      s.progress = paged.update(camera, size, size);
      s.image.stats =
          caster.render(tf, settings, camera, {target.framebuffer(), 0, 0, size, size}, true);
      ++s.frames;
      if (s.progress.converged || s.frames >= maxFrames) {
        break;
      }
      paged.waitForBricks(200);
    }
    s.image.width = size;
    s.image.height = size;
    s.image.rgba = target.readPixels();
    EXPECT_EQ(gl::pendingErrors(), "");
    return s;
  }
};

TEST_F(PagedTest, AtFullDetailTheConvergedImageIsTheInCoreOne) {
  const Volume v = loadVolume("synthetic:marschner-lobb:40");
  const zarr::Store store = storeOf(v, "ml.ome.zarr");
  PagedOptions po;
  po.brick = 16;
  po.lodFull = true;
  const TransferFunction tf = marschnerLobbBand();
  // Unshaded front to back; shaded back to front (gradients reach across brick borders).
  for (const bool shadedBackToFront : {false, true}) {
    SCOPED_TRACE(shadedBackToFront ? "shaded, back to front" : "unshaded, front to back");
    RenderSettings s;
    s.shading.enabled = shadedBackToFront;
    s.compositing = shadedBackToFront ? Compositing::BackToFront : Compositing::FrontToBack;
    const Image whole = render(v, tf, s, Camera{}, 48, 48);
    const Streamed streamed = stream(store, po, tf, s, Camera{}, 48);
    EXPECT_TRUE(streamed.progress.converged);
    EXPECT_EQ(streamed.progress.levels.at(0), static_cast<int>(streamed.progress.needed));
    EXPECT_LE(maxAbsDiff(whole, streamed.image), 1e-6);
  }
}

TEST_F(PagedTest, AnOrientedFloatStoreConvergesToItsInCoreImage) {
  Volume v = loadVolume("synthetic:sphere:20");
  v.oriented = true;
  v.directions = glm::dmat3(0, 0, 1, 1, 0, 0, 0, 1, 0);
  v.origin = {5.0, -3.0, 2.0};
  v.spacing = {1.0, 0.5, 2.0};
  const zarr::Store store = storeOf(v, "sphere.ome.zarr");
  PagedOptions po;
  po.brick = 16;
  po.lodFull = true;
  const TransferFunction tf = TransferFunction::defaultRamp(v.range[0], v.range[1]);
  RenderSettings s;
  s.shading.enabled = true;
  const Image whole = render(v, tf, s, Camera{}, 40, 40);
  const Streamed streamed = stream(store, po, tf, s, Camera{}, 40);
  EXPECT_TRUE(streamed.progress.converged);
  EXPECT_LE(maxAbsDiff(whole, streamed.image), 1e-6);
}

TEST_F(PagedTest, TheFirstFrameDrawsTheCoarsestLevelWithoutWaiting) {
  const Volume v = loadVolume("synthetic:marschner-lobb:64");
  const zarr::Store store = storeOf(v, "ml.ome.zarr");
  PagedOptions po;
  po.brick = 16;
  po.lodFull = true;
  const TransferFunction tf = marschnerLobbBand();
  const Streamed first = stream(store, po, tf, RenderSettings{}, Camera{}, 32, 1);
  EXPECT_FALSE(first.progress.converged);
  EXPECT_EQ(first.progress.resident, 0u);
  // The coarsest level alone still draws the volume: rays hit it and take samples.
  EXPECT_GT(first.image.stats.rays, 0u);
  double alpha = 0.0;
  for (std::size_t i = 3; i < first.image.rgba.size(); i += 4) {
    alpha += first.image.rgba[i];
  }
  EXPECT_GT(alpha, 1.0);
}

TEST_F(PagedTest, ABudgetSmallerThanTheViewCoarsensAndStillConverges) {
  const Volume v = loadVolume("synthetic:marschner-lobb:64");
  const zarr::Store store = storeOf(v, "ml.ome.zarr");
  PagedOptions po;
  po.brick = 16;
  po.lodFull = true;
  // 64^3 at bricks of 16: 64 bricks at level 0; room for 20 slots of 17^3 bytes.
  po.gpuBudget = 20 * 17 * 17 * 17;
  const TransferFunction tf = marschnerLobbBand();
  const Streamed s = stream(store, po, tf, RenderSettings{}, Camera{}, 32);
  EXPECT_TRUE(s.progress.converged);
  EXPECT_TRUE(s.progress.coarsened);
  EXPECT_LE(s.progress.needed, 20u - 1u);  // the pinned coarsest brick takes a slot
  EXPECT_LT(s.progress.levels.at(0), 64);
}

}  // namespace
}  // namespace tfs::test
