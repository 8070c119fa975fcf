// The channel flags; see channel_options.h.
#include "app/channel_options.h"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <string>

#include "renderer/core/checked_number.h"
#include "renderer/core/error.h"

namespace tfs::app {

void addChannelOptions(CLI::App& cmd, RenderOptions& o) {
  cmd.add_option("--channel", o.channelSpecs,
                 "A channel to render, K[=PRESET] (channel K of VOLUME, from 0), repeated in "
                 "order; without it every channel of VOLUME. --tf goes to the first listed, "
                 "the others default to a ramp in their dye's colour (green, magenta, cyan, "
                 "yellow)")
      ->take_all()
      ->allow_extra_args(false);
  cmd.add_option("--channel-visible", o.channelVisible,
                 "K=on|off: show or hide the K-th channel rendered (its place in --channel's "
                 "list, from 0), repeated")
      ->take_all()
      ->allow_extra_args(false);
}

namespace {
/// Joins the volume at `path` to r.volume as a further channel (its channel 0) on its own grid,
/// placed in the same space (docs/contract.md §11); returns its channel number.
int joinVolume(const RenderOptions& o, const std::string& path, const std::string& where,
               ResolvedRender& r) {
  if (r.volume.channelCount() >= kMaxChannels) {
    throw InputError(where + ": " + path + ": the volume has " +
                     std::to_string(r.volume.channelCount()) + " channels already, the most " +
                     std::to_string(kMaxChannels));
  }
  RenderOptions own = o;
  own.spacing.clear();  // --spacing is VOLUME's
  Volume joined = loadVolume(path, std::nullopt, nullptr, resolveLoadOptions(own));
  if (joined.channelCount() > 1) {
    std::cerr << "note: " << where << ": " << path << " has " << joined.channelCount()
              << " channels; its channel 0 joins\n";
    joined.channels.clear();
  }
  textureToTexture(r.volume, joined);  // refuses an oriented volume beside an unoriented one
  joined.channelName = std::filesystem::path(path).filename().string();
  r.volume.channels.push_back(std::move(joined));
  return r.volume.channelCount() - 1;
}

/// The channel number K of --channel SPEC: an integer in range, a volume file to join, or a
/// clear refusal.
int channelNumber(const RenderOptions& o, const std::string& spec, const std::string& k,
                  ResolvedRender& r) {
  const int count = r.volume.channelCount();
  try {
    return static_cast<int>(parseInteger(k, "--channel", 0, count - 1));
  } catch (const InputError&) {
    std::error_code ec;
    if (std::filesystem::exists(k, ec) || k.rfind("synthetic:", 0) == 0) {
      return joinVolume(o, k, "--channel " + spec, r);
    }
    throw InputError("--channel " + spec + ": expected a channel number 0 to " +
                     std::to_string(count - 1) + " of " + std::to_string(count) +
                     " (optionally =PRESET), or a volume file to join");
  }
}

TransferFunction channelTf(const RenderOptions& o, const Volume& channel, int k,
                           const std::string& preset) {
  RenderOptions one = o;
  one.tfPath = preset;
  one.command = nullptr;
  if (preset.empty()) {
    return TransferFunction::channelRamp(k, channel.range[0], channel.range[1]);
  }
  return resolveTransferFunction(one, channel);
}
}  // namespace

void resolveChannels(const RenderOptions& o, ResolvedRender& r) {
  const int count = r.volume.channelCount();
  r.channels.clear();
  if (o.channelSpecs.empty() && !r.sceneChannels.empty()) {
    // The scene's list; --tf, when given, replaces the first one's TF.
    for (SceneChannel sc : r.sceneChannels) {
      if (!sc.path.empty()) {
        sc.source = joinVolume(o, resolveSceneVolume(sc.path, o.scenePath),
                               o.scenePath + ": volume.channels", r);
      } else if (sc.source >= count) {
        throw InputError(o.scenePath + ": volume.channels: channel " + std::to_string(sc.source) +
                         " of a volume of " + std::to_string(count));
      }
      ResolvedRender::Channel c;
      c.channel = sc.source;
      if (r.channels.empty() && !o.tfPath.empty()) {
        c.tf = r.tf;
      } else {
        c.tf = sc.tf ? *sc.tf
                     : channelTf(o, r.volume.channel(sc.source),
                                 std::min(sc.source, kMaxChannels - 1), "");
      }
      c.visible = sc.visible;
      r.channels.push_back(std::move(c));
    }
  } else if (o.channelSpecs.empty()) {
    for (int k = 0; k < count; ++k) {
      ResolvedRender::Channel c;
      c.channel = k;
      c.tf = (k == 0 && (count == 1 || !o.tfPath.empty()))
                 ? r.tf
                 : channelTf(o, r.volume.channel(k), k, "");
      r.channels.push_back(std::move(c));
    }
  } else {
    if (o.channelSpecs.size() > static_cast<std::size_t>(kMaxChannels)) {
      throw InputError("--channel: " + std::to_string(o.channelSpecs.size()) +
                       " channels listed; at most " + std::to_string(kMaxChannels) +
                       " render together");
    }
    for (const std::string& spec : o.channelSpecs) {
      const auto eq = spec.find('=');
      const std::string k = spec.substr(0, eq);
      const std::string preset = eq == std::string::npos ? "" : spec.substr(eq + 1);
      if (eq != std::string::npos && preset.empty()) {
        throw InputError("--channel " + spec + ": an empty preset after '='");
      }
      ResolvedRender::Channel c;
      c.channel = channelNumber(o, spec, k, r);
      const Volume& v = r.volume.channel(c.channel);
      if (!preset.empty()) {
        c.tf = channelTf(o, v, c.channel, preset);
      } else if (r.channels.empty() && !o.tfPath.empty()) {
        c.tf = c.channel == 0 ? r.tf : resolveTransferFunction(o, v);
      } else {
        c.tf = channelTf(o, v, std::min(c.channel, kMaxChannels - 1), "");
      }
      r.channels.push_back(std::move(c));
    }
  }
  for (const std::string& text : o.channelVisible) {
    const auto eq = text.find('=');
    const std::string value = eq == std::string::npos ? "" : text.substr(eq + 1);
    const int n = static_cast<int>(r.channels.size());
    long long k = -1;
    try {
      k = parseInteger(text.substr(0, eq), "--channel-visible", 0, n - 1);
    } catch (const InputError&) {
      k = -1;
    }
    if (k < 0 || (value != "on" && value != "off")) {
      throw InputError("--channel-visible " + text + ": expected K=on|off with K from 0 to " +
                       std::to_string(n - 1) + " (the place among the " + std::to_string(n) +
                       " channels rendered)");
    }
    r.channels[static_cast<std::size_t>(k)].visible = value == "on";
  }
  r.tf = r.channels.front().tf;
}

void describeChannels(const ResolvedRender& r) {
  std::cout << "channels: " << r.channels.size() << " of " << r.volume.channelCount() << ", mix "
            << nameOf(kChannelMixNames, r.settings.mix) << "\n";
  for (std::size_t i = 0; i < r.channels.size(); ++i) {
    const auto& c = r.channels[i];
    const Volume& v = r.volume.channel(c.channel);
    const std::string name =
        v.channelName.empty() ? "channel " + std::to_string(c.channel) : v.channelName;
    std::cout << "  " << i << ": channel " << c.channel << " (" << name << ", values " << v.range[0]
              << " .. " << v.range[1] << "), TF " << c.tf.name << ", "
              << (c.visible ? "visible" : "hidden") << "\n";
  }
}

bool rendersChannels(const ResolvedRender& r) {
  return r.volume.channelCount() > 1 || r.channels.size() != 1 || r.channels[0].channel != 0 ||
         !r.channels[0].visible;
}

void useSingleChannel(ResolvedRender& r, const char* command) {
  const ResolvedRender::Channel* shown = nullptr;
  int visible = 0;
  for (const auto& c : r.channels) {
    if (c.visible) {
      shown = &c;
      ++visible;
    }
  }
  if (visible != 1) {
    throw InputError(std::string(command) + ": shows one channel of a multi-channel volume (" +
                     std::to_string(visible) +
                     " visible); pick it with --channel K, or hide the others with "
                     "--channel-visible");
  }
  const bool several = r.volume.channelCount() > 1;
  if (shown->channel != 0) {
    Volume one = r.volume.channel(shown->channel);
    one.channels.clear();
    r.volume = std::move(one);
  } else {
    r.volume.channels.clear();
  }
  if (several) {
    // Named apart from its file, which holds every channel (a ParaView script then carries the
    // voxels of this one).
    r.volume.source += " (channel " + std::to_string(shown->channel) + ")";
  }
  TransferFunction tf = shown->tf;
  r.tf = tf;
  r.channels = {{0, std::move(tf), true}};
}

std::vector<ChannelLayer> channelLayers(const ResolvedRender& r) {
  std::vector<ChannelLayer> layers;
  for (const auto& c : r.channels) {
    layers.push_back({c.channel, &c.tf, c.visible});
  }
  return layers;
}

}  // namespace tfs::app
