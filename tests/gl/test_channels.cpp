// Multi-channel renders (docs/model.md, Channels) against their closed forms and definitions: the
// physical mix of two homogeneous slabs, one visible channel as the scalar render bit for bit,
// additive as the sum of single renders, max as the sum of MIPs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "gl_test_support.h"
#include "renderer/core/error.h"
#include "renderer/gpu/channel_renderer.h"
#include "renderer/gpu/gl.h"
#include "renderer/render/ray_probe.h"
#include "renderer/volume/synthetic.h"

using namespace tfs;
using namespace tfs::test;

namespace {

class Channels : public GlTest {
 protected:
  static void SetUpTestSuite() {
    GlTest::SetUpTestSuite();
    channels_ = std::make_unique<ChannelRenderer>();
  }
  static void TearDownTestSuite() {
    channels_.reset();
    GlTest::TearDownTestSuite();
  }

  /// Two channels on one grid: `a` as channel 0 and `b` (its voxels) as channel 1.
  static Volume twoChannels(const std::string& a, const std::string& b) {
    Volume v = makeSynthetic(a);
    Volume c = makeSynthetic(b);
    c.channelName = "channel 1";
    v.channelName = "channel 0";
    v.channels.push_back(std::move(c));
    return v;
  }
  static TransferFunction flat(const glm::dvec3& colour, double alpha) {
    TransferFunction tf;
    tf.color = {{0.0, colour}};
    tf.opacity = {{0.0, alpha}};
    return tf;
  }
  Image renderChannels(const Volume& v, const std::vector<ChannelLayer>& layers,
                       const RenderSettings& s, const Camera& camera, int size = 16) {
    if (uploadedChannels_ != v.id.value()) {
      channels_->setVolume(v);
      uploadedChannels_ = v.id.value();
    }
    gl::OffscreenTarget target(size, size);
    Image img;
    img.width = size;
    img.height = size;
    img.stats = channels_->render(layers, s, camera, {target.framebuffer(), 0, 0, size, size});
    img.rgba = target.readPixels();
    EXPECT_EQ(gl::pendingErrors(), "");
    return img;
  }
  static Camera oblique() {
    Camera c;
    c.azimuth = 35.0;
    c.elevation = 25.0;
    return c;
  }

  static std::unique_ptr<ChannelRenderer> channels_;
  static std::uint64_t uploadedChannels_;
};

/// What `f` throws as InputError ("" when it does not).
template <typename F>
std::string refusal(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::unique_ptr<ChannelRenderer> Channels::channels_;
std::uint64_t Channels::uploadedChannels_ = 0;

}  // namespace

TEST_F(Channels, TwoOverlappingSlabsMixAsTheirClosedForm) {
  // Two homogeneous media filling the same 8 x 8 x 40 box, seen along z: every central ray
  // crosses D = 40 voxels of both. κ_k = −ln(1 − α_k) per voxel (Δt_ref = 1 voxel);
  // α = 1 − e^(−(κ1+κ2)D), C = α·(κ1·Ĉ1 + κ2·Ĉ2)/(κ1 + κ2).
  const Volume v = twoChannels("synthetic:constant:8,8,40:1", "synthetic:constant:8,8,40:2");
  const glm::dvec3 c1(0.9, 0.2, 0.1);
  const glm::dvec3 c2(0.1, 0.3, 0.9);
  const double a1 = 0.03;
  const double a2 = 0.07;
  const TransferFunction tf1 = flat(c1, a1);
  const TransferFunction tf2 = flat(c2, a2);
  const double k1 = -std::log(1.0 - a1);
  const double k2 = -std::log(1.0 - a2);
  const double d = 40.0;
  const double alpha = 1.0 - std::exp(-(k1 + k2) * d);
  const glm::dvec3 colour = alpha * (k1 * c1 + k2 * c2) / (k1 + k2);
  for (const Compositing order : {Compositing::FrontToBack, Compositing::BackToFront}) {
    for (const double step : {0.7, 1.5}) {
      RenderSettings s;
      s.step = step;
      s.compositing = order;
      s.earlyTermination = false;
      const Image img = renderChannels(v, {{0, &tf1, true}, {1, &tf2, true}}, s, axisCamera());
      const std::string what =
          std::string(order == Compositing::FrontToBack ? "front-to-back" : "back-to-front") +
          ", step " + std::to_string(step);
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(img.at(8, 8, c), colour[c], 2e-4) << what << ", colour " << c;
      }
      EXPECT_NEAR(img.at(8, 8, 3), alpha, 2e-4) << what << ", alpha";
    }
  }
}

TEST_F(Channels, OneVisibleChannelIsTheScalarRenderBitForBit) {
  const Volume v = twoChannels("synthetic:marschner-lobb:24", "synthetic:sphere:24");
  const TransferFunction band = marschnerLobbBand();
  const TransferFunction ramp =
      TransferFunction::channelRamp(1, v.channel(1).range[0], v.channel(1).range[1]);
  RenderSettings s;
  s.shading.enabled = true;
  const Image both0 = renderChannels(v, {{0, &band, true}, {1, &ramp, false}}, s, oblique(), 32);
  const Image alone0 = render(v.channel(0), band, s, oblique(), 32, 32);
  EXPECT_EQ(maxAbsDiff(both0, alone0), 0.0) << "channel 0 alone";
  Volume second = v.channel(1);
  const Image both1 = renderChannels(v, {{0, &band, false}, {1, &ramp, true}}, s, oblique(), 32);
  const Image alone1 = render(second, ramp, s, oblique(), 32, 32);
  EXPECT_EQ(maxAbsDiff(both1, alone1), 0.0) << "channel 1 alone";
}

TEST_F(Channels, ATransparentSecondChannelChangesNothingInThePhysicalMix) {
  // The mix's own arithmetic (optical depths, κ-weighted colour, the product of transmittances)
  // with a channel that never absorbs: the scalar render, to float rounding, in both orders,
  // shaded (the normal is channel 0's, the only one with κ > 0). (With non-associated colours a
  // transparent sample alone emits its Ĉ, while the mixture's Ĉ is 0 where κ = 0: they differ by
  // the model's definition.)
  const Volume v = twoChannels("synthetic:marschner-lobb:24", "synthetic:sphere:24");
  const TransferFunction band = marschnerLobbBand();
  const TransferFunction none = flat(glm::dvec3(1.0, 0.0, 0.0), 0.0);
  for (const bool shaded : {false, true}) {
    for (const Compositing order : {Compositing::FrontToBack, Compositing::BackToFront}) {
      RenderSettings s;
      s.shading.enabled = shaded;
      s.compositing = order;
      const Image mixed = renderChannels(v, {{0, &band, true}, {1, &none, true}}, s, oblique(), 32);
      const Image alone = render(v.channel(0), band, s, oblique(), 32, 32);
      EXPECT_LT(maxAbsDiff(mixed, alone), 2e-5)
          << (shaded ? "shaded, " : "")
          << (order == Compositing::FrontToBack ? "front-to-back" : "back-to-front");
    }
  }
}

TEST_F(Channels, AdditiveIsTheSumOfSingleRendersAndMaxTheSumOfMips) {
  const Volume v = twoChannels("synthetic:marschner-lobb:24", "synthetic:sphere:24");
  const TransferFunction band = marschnerLobbBand();
  const TransferFunction ramp =
      TransferFunction::channelRamp(1, v.channel(1).range[0], v.channel(1).range[1]);
  for (const ChannelMix mix : {ChannelMix::Additive, ChannelMix::Max}) {
    RenderSettings s;
    s.mix = mix;
    const Image summed = renderChannels(v, {{0, &band, true}, {1, &ramp, true}}, s, oblique(), 32);
    RenderSettings one = s;
    one.mode = mix == ChannelMix::Max ? RenderMode::MaximumIntensity : RenderMode::Composite;
    const Image a = render(v.channel(0), band, one, oblique(), 32, 32);
    Volume second = v.channel(1);
    const Image b = render(second, ramp, one, oblique(), 32, 32);
    double worst = 0.0;
    double largest = 0.0;
    for (std::size_t i = 0; i < summed.rgba.size(); ++i) {
      const bool alpha = i % 4 == 3;
      const double expected =
          alpha ? std::min(1.0, static_cast<double>(a.rgba[i]) + b.rgba[i]) : a.rgba[i] + b.rgba[i];
      worst = std::max(worst, std::abs(summed.rgba[i] - expected));
      largest = std::max(largest, expected);
    }
    EXPECT_LT(worst, 1e-6) << nameOf(kChannelMixNames, mix);
    EXPECT_GT(largest, 0.2) << "the channels show";
  }
}

TEST_F(Channels, WhatThePhysicalMixCannotCarryIsRefused) {
  const Volume v = twoChannels("synthetic:constant:8,8,8:1", "synthetic:constant:8,8,8:2");
  const TransferFunction tf = flat(glm::dvec3(1.0), 0.1);
  RenderSettings s;
  s.classification = Classification::PreIntegrated;
  const std::string message = refusal([&] {
    renderChannels(v, {{0, &tf, true}, {1, &tf, true}}, s, axisCamera());
  });
  EXPECT_NE(message.find("pre-integrated"), std::string::npos) << message;
  const std::string range = refusal([&] {
    renderChannels(v, {{0, &tf, true}, {2, &tf, true}}, RenderSettings{}, axisCamera());
  });
  EXPECT_NE(range.find("channel 2"), std::string::npos) << range;
}

TEST_F(Channels, SkippingTheMixLeapsOnlyWhereEveryChannelIsEmpty) {
  // Channel 0's TF leaves most of the stack empty, channel 1's other blocks: a block skipped for
  // channel 0 alone would lose channel 1 there.
  const Volume v = makeSynthetic("synthetic:cells:48:2");
  TransferFunction nuclei;
  nuclei.color = {{0.0, glm::dvec3(0.0, 1.0, 0.0)}};
  nuclei.opacity = {{0.0, 0.0}, {1500.0, 0.0}, {3500.0, 0.4}};
  TransferFunction membranes;
  membranes.color = {{0.0, glm::dvec3(1.0, 0.0, 1.0)}};
  membranes.opacity = {{0.0, 0.0}, {600.0, 0.0}, {2000.0, 0.3}};
  RenderSettings on;
  RenderSettings off;
  off.emptySpaceSkipping = false;
  const std::vector<ChannelLayer> layers{{0, &nuclei, true}, {1, &membranes, true}};
  gl::OffscreenTarget a(48, 48);
  gl::OffscreenTarget b(48, 48);
  channels_->setVolume(v);
  uploadedChannels_ = v.id.value();
  const RenderStats skipped =
      channels_->render(layers, on, oblique(), {a.framebuffer(), 0, 0, 48, 48}, true);
  const RenderStats full =
      channels_->render(layers, off, oblique(), {b.framebuffer(), 0, 0, 48, 48}, true);
  const std::vector<float> pa = a.readPixels();
  const std::vector<float> pb = b.readPixels();
  double worst = 0.0;
  double largest = 0.0;
  for (std::size_t i = 0; i < pa.size(); ++i) {
    worst = std::max(worst, static_cast<double>(std::abs(pa[i] - pb[i])));
    largest = std::max(largest, static_cast<double>(pb[i]));
  }
  EXPECT_EQ(worst, 0.0) << "skipping changed the mixed image";
  EXPECT_GT(largest, 0.2) << "the channels show";
  EXPECT_GT(skipped.samplesSkipped, 0u) << "the empty blocks were leapt over";
  EXPECT_EQ(full.samplesSkipped, 0u);
}

TEST_F(Channels, TheProbeMarchesTheMixAsTheGpuDoes) {
  // The CPU probe's mix (every channel's table, the product of transmittances, the κ-weighted
  // colour, the strongest channel's normal) against the GPU's pixel, shaded and not, both orders.
  const Volume v = makeSynthetic("synthetic:cells:32:3");
  std::vector<TransferFunction> tfs;
  for (int k = 0; k < 3; ++k) {
    const Volume& c = v.channel(k);
    tfs.push_back(TransferFunction::channelRamp(k, c.range[0], c.range[1]));
  }
  const std::vector<ChannelLayer> layers{
      {0, &tfs[0], true}, {1, &tfs[1], true}, {2, &tfs[2], true}};
  const int size = 24;
  for (const bool shaded : {false, true}) {
    for (const Compositing order : {Compositing::FrontToBack, Compositing::BackToFront}) {
      RenderSettings s;
      s.shading.enabled = shaded;
      s.compositing = order;
      const Image gpu = renderChannels(v, layers, s, oblique(), size);
      double worst = 0.0;
      for (const auto& [i, j] : {std::pair{12, 12}, std::pair{8, 15}, std::pair{16, 9}}) {
        ProbeRequest req;
        req.width = size;
        req.height = size;
        req.i = i;
        req.j = j;
        req.mix = {{&v.channel(1), &tfs[1]}, {&v.channel(2), &tfs[2]}};
        const ProbeResult p = probeRay(v.channel(0), tfs[0], s, oblique(), req, BlockRanges{});
        ASSERT_EQ(p.samples.empty() ? 0u : p.samples[0].channels.size(), 3u);
        for (int c = 0; c < 4; ++c) {
          worst = std::max(worst, std::abs(p.pixel[c] - gpu.at(i, j, c)));
        }
      }
      EXPECT_LT(worst, 2e-5) << (shaded ? "shaded, " : "")
                             << (order == Compositing::FrontToBack ? "front-to-back"
                                                                   : "back-to-front");
    }
  }
}

TEST_F(Channels, AJoinedCoarserVolumeMixesAsTheClosedFormWhereTheTwoOverlap) {
  // The second medium comes from another file on a coarser grid (half the voxels, twice the
  // spacing): unoriented, both are centred, so a volume of equal extent coincides with the
  // first and the two-slab closed form holds; one of half the width leaves the first alone
  // beside it (nothing outside its own box).
  Volume v = makeSynthetic("synthetic:constant:8,8,40:1");
  Volume joined = makeSynthetic("synthetic:constant:4,4,20:2");
  joined.spacing = glm::dvec3(2.0);
  Volume narrow = makeSynthetic("synthetic:constant:2,2,20:2");
  narrow.spacing = glm::dvec3(2.0);
  v.channels.push_back(joined);
  v.channels.push_back(narrow);
  const glm::dvec3 c1(0.9, 0.2, 0.1);
  const glm::dvec3 c2(0.1, 0.3, 0.9);
  const TransferFunction tf1 = flat(c1, 0.03);
  const TransferFunction tf2 = flat(c2, 0.07);
  const double k1 = -std::log(1.0 - 0.03);
  const double k2 = -std::log(1.0 - 0.07);
  const double both = 1.0 - std::exp(-(k1 + k2) * 40.0);
  const glm::dvec3 mixed = both * (k1 * c1 + k2 * c2) / (k1 + k2);
  const double alone = 1.0 - std::exp(-k1 * 40.0);
  for (const Compositing order : {Compositing::FrontToBack, Compositing::BackToFront}) {
    for (const double step : {0.7, 1.5}) {
      RenderSettings s;
      s.step = step;
      s.compositing = order;
      s.earlyTermination = false;
      const std::string what =
          std::string(order == Compositing::FrontToBack ? "front-to-back" : "back-to-front") +
          ", step " + std::to_string(step);
      const Image full = renderChannels(v, {{0, &tf1, true}, {1, &tf2, true}, {2, &tf2, false}}, s,
                                        axisCamera(), 64);
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(full.at(32, 32, c), mixed[c], 2e-4) << what << ", colour " << c;
      }
      EXPECT_NEAR(full.at(32, 32, 3), both, 2e-4) << what;
      // The narrow one covers x in [-2, 2] mm; pixel 27 lies at x = -2.9 (0.65 mm a pixel).
      const Image part = renderChannels(v, {{0, &tf1, true}, {1, &tf2, false}, {2, &tf2, true}}, s,
                                        axisCamera(), 64);
      EXPECT_NEAR(part.at(32, 32, 3), both, 2e-4) << what << ", inside the narrow box";
      EXPECT_NEAR(part.at(27, 32, 3), alone, 2e-4) << what << ", beside it: the first alone";
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(part.at(27, 32, c), alone * c1[c], 2e-4) << what << ", colour " << c;
      }
    }
  }
}

TEST_F(Channels, OnePackedTextureMixesAsTheChannelsOwnTextures) {
  // The mix from one RGBA texture (one fetch a step for every channel) against each channel's own
  // texture: the same texel values, the same filtering, the same image.
  const Volume v = makeSynthetic("synthetic:cells:32:3");
  std::vector<TransferFunction> tfs;
  for (int k = 0; k < 3; ++k) {
    tfs.push_back(TransferFunction::channelRamp(k, v.channel(k).range[0], v.channel(k).range[1]));
  }
  const std::vector<ChannelLayer> layers{
      {2, &tfs[2], true}, {0, &tfs[0], true}, {1, &tfs[1], true}};
  for (const bool shaded : {false, true}) {
    for (const bool exact : {false, true}) {
      RenderSettings s;
      s.shading.enabled = shaded;
      s.exactFiltering = exact;
      const auto image = [&](const char* textures) {
        setenv("TFS_CHANNEL_TEXTURES", textures, 1);
        ChannelRenderer r;
        r.setVolume(v);
        unsetenv("TFS_CHANNEL_TEXTURES");
        gl::OffscreenTarget target(24, 24);
        r.render(layers, s, oblique(), {target.framebuffer(), 0, 0, 24, 24});
        return target.readPixels();
      };
      const std::vector<float> packed = image("packed");
      const std::vector<float> separate = image("separate");
      double worst = 0.0;
      double largest = 0.0;
      for (std::size_t i = 0; i < packed.size(); ++i) {
        worst = std::max(worst, static_cast<double>(std::abs(packed[i] - separate[i])));
        largest = std::max(largest, static_cast<double>(separate[i]));
      }
      EXPECT_LT(worst, 1e-6) << (shaded ? "shaded, " : "") << (exact ? "exact" : "hardware");
      EXPECT_GT(largest, 0.2);
    }
  }
}
