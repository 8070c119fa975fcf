// The GUI's channels without a window: a multi-channel volume opens with each channel in its dye's
// ramp, selecting a channel swaps the document's TF and the editor's history with that channel's
// (each keeps its own), solo shows one alone and again all, and a scene's channels round-trip.
#include <gtest/gtest.h>

#include "app/channels_controller.h"
#include "renderer/volume/synthetic.h"

namespace tfs::app {
namespace {

TEST(ChannelsController, SelectingAChannelSwapsTheDocumentsTfAndHistoryWithItsOwn) {
  const Volume v = makeSynthetic("synthetic:cells:16:3");
  ChannelsController c;
  TransferFunction doc = TransferFunction::channelRamp(0, v.range[0], v.range[1]);
  ui::TfEditorState editor;
  editor.history.reset(doc);
  c.reset(v, doc);
  ASSERT_EQ(c.count(), 3);
  EXPECT_TRUE(c.several());
  EXPECT_EQ(c.channel(1).name, "membranes");
  EXPECT_EQ(c.channel(2).tf.color.front().rgb, glm::dvec3(0.0, 1.0, 1.0)) << "cyan";
  // An edit of channel 0, then channel 1 selected: channel 0 keeps the edit and its undo.
  doc.opacity.back().alpha = 0.9;
  editor.history.commit(doc);
  Histogram histogram;
  const std::uint64_t before = c.version();
  c.select(1, v, doc, editor, histogram);
  EXPECT_GT(c.version(), before);
  EXPECT_EQ(c.selected(), 1);
  EXPECT_EQ(doc.color.front().rgb, glm::dvec3(1.0, 0.0, 1.0)) << "channel 1's magenta";
  EXPECT_FALSE(editor.history.canUndo()) << "channel 1's own history";
  EXPECT_DOUBLE_EQ(histogram.lo, v.channel(1).range[0]) << "channel 1's histogram";
  EXPECT_DOUBLE_EQ(c.tfOf(0, doc).opacity.back().alpha, 0.9);
  c.select(0, v, doc, editor, histogram);
  EXPECT_DOUBLE_EQ(doc.opacity.back().alpha, 0.9);
  EXPECT_TRUE(editor.history.canUndo()) << "channel 0's undo came back with it";
  const std::vector<ChannelLayer> layers = c.layers(doc);
  ASSERT_EQ(layers.size(), 3u);
  EXPECT_EQ(layers[0].tf, &doc) << "the selected channel renders the document's TF";
}

TEST(ChannelsController, SoloShowsOneAloneAndAgainAll) {
  const Volume v = makeSynthetic("synthetic:cells:16:3");
  ChannelsController c;
  c.reset(v, TransferFunction::defaultRamp(0.0, 1.0));
  c.solo(1);
  EXPECT_FALSE(c.channel(0).visible);
  EXPECT_TRUE(c.channel(1).visible);
  EXPECT_FALSE(c.channel(2).visible);
  c.solo(1);
  for (int k = 0; k < 3; ++k) {
    EXPECT_TRUE(c.channel(k).visible) << k;
  }
  c.setVisible(2, false);
  EXPECT_FALSE(c.layers(TransferFunction{})[2].visible);
}

TEST(ChannelsController, AScenesChannelsRoundTripAndAScalarVolumeHasNone) {
  const Volume v = makeSynthetic("synthetic:cells:16:2");
  ChannelsController c;
  TransferFunction doc = TransferFunction::defaultRamp(0.0, 1.0);
  c.reset(v, doc);
  c.setVisible(1, false);
  const std::vector<SceneChannel> saved = c.toScene(doc);
  ASSERT_EQ(saved.size(), 2u);
  EXPECT_FALSE(saved[1].visible);
  EXPECT_EQ(saved[1].name, "membranes");
  ChannelsController again;
  TransferFunction other = TransferFunction::defaultRamp(5.0, 6.0);
  again.reset(v, other);
  again.apply(saved, other);
  EXPECT_FALSE(again.channel(1).visible);
  EXPECT_TRUE(other.sameContent(doc)) << "the selected channel's TF into the document's";
  // A volume joined from a file is not opened in the window: its entry changes no channel.
  SceneChannel joined;
  joined.path = "pet.nii.gz";
  joined.visible = false;
  joined.tf = TransferFunction::defaultRamp(-1.0, 1.0);
  again.apply({joined}, other);
  EXPECT_TRUE(again.channel(0).visible);
  EXPECT_TRUE(other.sameContent(doc));
  ChannelsController scalar;
  scalar.reset(makeSynthetic("synthetic:sphere:8"), doc);
  EXPECT_FALSE(scalar.several());
  EXPECT_TRUE(scalar.toScene(doc).empty()) << "a scalar volume's scene stays as it was";
}

}  // namespace
}  // namespace tfs::app
