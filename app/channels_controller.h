// The channels of a multi-channel volume in the GUI (docs/contract.md §11): each channel's TF,
// name and visibility, which one the editor edits, and the layers a render mixes. The editor
// always edits Document::tf; selecting another channel puts the document's TF and the editor's
// state (its undo history included) back into the channel they belong to and takes the new
// channel's out, so each channel keeps its own TF and history. GL-free: App hands the layers to
// the casters, and tests drive it without a display.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "app/document.h"
#include "renderer/render/channel_layer.h"
#include "ui/tf_editor.h"

namespace tfs::app {

class ChannelsController {
 public:
  struct Channel {
    std::string name;
    TransferFunction tf;  ///< the selected channel's is Document::tf while it is selected
    bool visible = true;
    ui::TfEditorState editor;  ///< the same: the editor's state while another is selected
  };

  /// A newly landed volume: one channel per channel of `volume`, the first with `first` (the TF
  /// the document opened it with), the others with their dye's ramp; the first selected. A
  /// scalar volume has one channel and nothing to show.
  void reset(const Volume& volume, const TransferFunction& first);
  int count() const { return static_cast<int>(channels_.size()); }
  /// More than one channel: the channel list shows and renders mix.
  bool several() const { return channels_.size() > 1; }
  int selected() const { return selected_; }
  const Channel& channel(int k) const { return channels_.at(static_cast<std::size_t>(k)); }

  /// Makes channel k the one the editor edits: `tf` and `editor` (the document's and the
  /// editor's) go back to the channel selected until now, and channel k's come out into them.
  /// `histogram` becomes channel k's (computed from `volume`).
  void select(int k, const Volume& volume, TransferFunction& tf, ui::TfEditorState& editor,
              Histogram& histogram);
  void setVisible(int k, bool visible);
  /// Shows channel k alone, or, when it already shows alone, every channel again.
  void solo(int k);
  /// Channel k's TF now: the document's for the selected channel.
  const TransferFunction& tfOf(int k, const TransferFunction& docTf) const;
  /// The layers to render, in channel order (the selected one's TF the document's).
  std::vector<ChannelLayer> layers(const TransferFunction& docTf) const;
  /// A channel's TF as the scene saves it, with the visibility and names.
  std::vector<SceneChannel> toScene(const TransferFunction& docTf) const;
  /// A scene's volume.channels over the channels on show (the selected one's TF into `docTf`).
  /// Entries naming a channel the volume lacks are left out.
  void apply(const std::vector<SceneChannel>& scene, TransferFunction& docTf);

  /// Counts every change of visibility, selection or an unselected channel's TF (the views key
  /// on it beside the document's TF version).
  std::uint64_t version() const { return version_; }

 private:
  std::vector<Channel> channels_;
  int selected_ = 0;
  std::uint64_t version_ = 0;
};

}  // namespace tfs::app
