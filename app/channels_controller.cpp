// The GUI's channels; see channels_controller.h.
#include "app/channels_controller.h"

#include <utility>

namespace tfs::app {

void ChannelsController::reset(const Volume& volume, const TransferFunction& first) {
  channels_.clear();
  for (int k = 0; k < volume.channelCount(); ++k) {
    const Volume& c = volume.channel(k);
    Channel ch;
    ch.name = c.channelName.empty() ? "channel " + std::to_string(k) : c.channelName;
    ch.tf = k == 0 ? first : TransferFunction::channelRamp(k, c.range[0], c.range[1]);
    ch.editor.history.reset(ch.tf);
    channels_.push_back(std::move(ch));
  }
  selected_ = 0;
  ++version_;
}

void ChannelsController::select(int k, const Volume& volume, TransferFunction& tf,
                                ui::TfEditorState& editor, Histogram& histogram) {
  if (k < 0 || k >= count() || k == selected_) {
    return;
  }
  Channel& from = channels_[static_cast<std::size_t>(selected_)];
  from.tf = std::exchange(tf, channels_[static_cast<std::size_t>(k)].tf);
  from.editor = std::exchange(editor, channels_[static_cast<std::size_t>(k)].editor);
  tf.markChanged();
  selected_ = k;
  histogram = computeHistogram(volume.channel(k), 512);
  editor.viewSet = false;  // the canvas spans the new channel's values
  ++version_;
}

void ChannelsController::setVisible(int k, bool visible) {
  Channel& c = channels_.at(static_cast<std::size_t>(k));
  if (c.visible != visible) {
    c.visible = visible;
    ++version_;
  }
}

void ChannelsController::solo(int k) {
  bool alone = channels_.at(static_cast<std::size_t>(k)).visible;
  for (int i = 0; i < count(); ++i) {
    alone = alone && (i == k || !channels_[static_cast<std::size_t>(i)].visible);
  }
  for (int i = 0; i < count(); ++i) {
    setVisible(i, alone || i == k);
  }
}

const TransferFunction& ChannelsController::tfOf(int k, const TransferFunction& docTf) const {
  return k == selected_ ? docTf : channels_.at(static_cast<std::size_t>(k)).tf;
}

std::vector<ChannelLayer> ChannelsController::layers(const TransferFunction& docTf) const {
  std::vector<ChannelLayer> out;
  out.reserve(channels_.size());
  for (int k = 0; k < count(); ++k) {
    out.push_back({k, &tfOf(k, docTf), channels_[static_cast<std::size_t>(k)].visible});
  }
  return out;
}

std::vector<SceneChannel> ChannelsController::toScene(const TransferFunction& docTf) const {
  std::vector<SceneChannel> out;
  if (!several()) {
    return out;
  }
  out.reserve(channels_.size());
  for (int k = 0; k < count(); ++k) {
    SceneChannel c;
    c.source = k;
    c.tf = tfOf(k, docTf);
    c.visible = channels_[static_cast<std::size_t>(k)].visible;
    c.name = channels_[static_cast<std::size_t>(k)].name;
    out.push_back(std::move(c));
  }
  return out;
}

void ChannelsController::apply(const std::vector<SceneChannel>& scene, TransferFunction& docTf) {
  for (const SceneChannel& c : scene) {
    // A volume joined from another file is not opened in the window (yet): left out.
    if (!c.path.empty() || c.source < 0 || c.source >= count()) {
      continue;
    }
    Channel& ch = channels_[static_cast<std::size_t>(c.source)];
    ch.visible = c.visible;
    if (!c.name.empty()) {
      ch.name = c.name;
    }
    if (c.tf) {
      if (c.source == selected_) {
        docTf = *c.tf;
        docTf.markChanged();
      } else {
        ch.tf = *c.tf;
        ch.editor.history.reset(ch.tf);
      }
    }
  }
  ++version_;
}

}  // namespace tfs::app
