// The channel flags of the commands that render (docs/model.md, Channels): --channel,
// --channel-visible, and what they resolve to over a volume's channels.
#pragma once

#include <vector>

#include "app/render_options.h"
#include "renderer/render/channel_layer.h"

namespace tfs::app {

/// Adds --channel SPEC[=PRESET] (repeated) and --channel-visible K=on|off (repeated).
void addChannelOptions(CLI::App& cmd, RenderOptions& o);
/// r.channels from the flags over r.volume's channels, r.tf being --tf's (or the default's):
/// without --channel every channel in order, with it exactly those listed. --tf goes to the
/// first; the others without a preset get their dye's ramp (TransferFunction::channelRamp), as
/// does the first of a multi-channel volume without --tf. r.tf becomes the first's. Throws
/// InputError naming the flag and the problem.
void resolveChannels(const RenderOptions& o, ResolvedRender& r);
/// For a command that shows one channel: the one visible channel becomes r.volume and r.tf.
/// Throws InputError naming `command` when several are visible.
void useSingleChannel(ResolvedRender& r, const char* command);
/// r.channels as the layers ChannelRenderer renders (pointing into r).
std::vector<ChannelLayer> channelLayers(const ResolvedRender& r);
/// Prints one line per channel rendered: its number, name, range, TF and visibility.
void describeChannels(const ResolvedRender& r);
/// Whether r renders through ChannelRenderer (a multi-channel volume, or channels listed).
bool rendersChannels(const ResolvedRender& r);

}  // namespace tfs::app
