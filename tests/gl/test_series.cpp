// A series played back (docs/contract.md §13): every step the player hands over, uploaded on a
// second context into the texture the last step held, renders as that step uploaded alone
// (difference 0), with the value ranges alone as with the full ones; the host cache stays within
// its budget while a whole series plays.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "gl_test_support.h"
#include "renderer/formats/volume/time_series.h"
#include "renderer/gpu/series_player.h"

namespace tfs::test {
namespace {

class SeriesPlayerTest : public GlTest {};

TEST_F(SeriesPlayerTest, PlayedStepsRenderAsTheStepsAlone) {
  const auto series = openTimeSeries("synthetic:beating:40:6");
  const TransferFunction tf = TransferFunction::defaultRamp(0.0, 1000.0);
  RenderSettings settings;
  settings.shading.enabled = true;
  const Camera camera;
  SharedContext shared(*context_);
  // Two steps' worth of cache: the player reads ahead within it.
  SeriesPlayer player(series, 2 * series->stepBytes(), [&shared](const std::function<void()>& job) {
    shared.makeCurrent();
    job();
    shared.release();
  });
  RayCaster caster;
  caster.setVolume(series->step(0));
  gl::OffscreenTarget target(48, 48);
  int refills = 0;
  for (int t = 1; t < series->steps(); ++t) {
    std::optional<PreparedStep> p;
    for (int tries = 0; tries < 500 && !(p && p->step == t); ++tries) {
      p = player.poll(t);
      if (!p) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
    }
    ASSERT_TRUE(p && p->step == t) << "step " << t << " never became ready";
    VolumeTexture old = caster.adoptVolume(*p->volume, std::move(p->texture), std::move(p->blocks));
    GLsync fence = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
    glFlush();
    player.recycle(std::move(old), fence);
    caster.render(tf, settings, camera, {target.framebuffer(), 0, 0, 48, 48}, false);
    Image played{48, 48, target.readPixels(), {}};
    const Image alone = render(series->step(t), tf, settings, camera, 48, 48);
    EXPECT_EQ(maxAbsDiff(played, alone), 0.0) << "step " << t;
    refills = static_cast<int>(player.stats().refills);
  }
  EXPECT_GE(refills, 3);  // the textures cycle: no new one for most steps
  EXPECT_LE(player.cache().stats().hostPeak, 2 * series->stepBytes());
}

}  // namespace
}  // namespace tfs::test
