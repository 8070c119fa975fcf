// The channels of a multi-channel volume in the window: their casters, the physical mix handed
// to the view's caster before each render, and the channel list in the Render tab.
#include <imgui.h>

#include <algorithm>
#include <array>
#include <string>

#include "app/gui_app.h"
#include "renderer/core/error.h"

namespace tfs::app {

void App::channelsAfterLoad(const Volume& volume, const std::vector<SceneChannel>& scene) {
  channelCasters_.clear();
  for (int k = 1; k < volume.channelCount(); ++k) {
    auto c = std::make_unique<RayCaster>(programs_);
    c->setVolume(volume.channel(k));
    channelCasters_.push_back(std::move(c));
  }
  packedChannels_ = makePackedTexture(volume);
  channels_.reset(volume, doc_.tf);
  channels_.apply(scene, doc_.tf);
  channelsNote_.clear();
}

const TransferFunction& App::syncChannels() {
  if (!channels_.several()) {
    return doc_.tf;
  }
  // Channel 0 is the view caster's own; a hidden channel absorbs and emits nothing (the
  // transparent TF for channel 0, left out of the mix for the others).
  std::vector<RayCaster::MixInput> inputs;
  std::array<int, 3> components{0, 0, 0};
  channelsNote_.clear();
  try {
    for (int k = 1; k < channels_.count(); ++k) {
      if (channels_.channel(k).visible && k - 1 < static_cast<int>(channelCasters_.size())) {
        components[std::min<std::size_t>(inputs.size(), 2)] = k;
        inputs.push_back(channelCasters_[static_cast<std::size_t>(k - 1)]->mixInput(
            channels_.tfOf(k, doc_.tf), doc_.settings));
      }
    }
    caster_.setMixChannels(std::move(inputs));
    caster_.setMixPacked(packedChannels_.texture ? packedChannels_.texture.id() : 0, 0, components);
  } catch (const InputError& e) {
    caster_.setMixChannels({});
    channelsNote_ = std::string(e.what()) + ": channel 0 alone is shown";
  }
  return channels_.channel(0).visible ? channels_.tfOf(0, doc_.tf)
                                      : TransferFunction::transparent();
}

void App::drawChannelList() {
  if (!channels_.several() || !doc_.volume) {
    return;
  }
  ImGui::TextUnformatted("Channels");
  ui::tooltip(
      "Every channel is a medium of its own in the same space: their extinctions and emissions "
      "add (the physical mix, docs/contract.md §11). Click a name to edit its TF over its own "
      "histogram");
  for (int k = 0; k < channels_.count(); ++k) {
    ImGui::PushID(k);
    const auto& c = channels_.channel(k);
    const TransferFunction& tf = channels_.tfOf(k, doc_.tf);
    const glm::dvec3 rgb = tf.color.empty() ? glm::dvec3(1.0) : tf.color.back().rgb;
    ImGui::ColorButton("##dye",
                       ImVec4(static_cast<float>(rgb.r), static_cast<float>(rgb.g),
                              static_cast<float>(rgb.b), 1.0f),
                       ImGuiColorEditFlags_NoTooltip, ImVec2(14, 14));
    ImGui::SameLine();
    bool visible = c.visible;
    if (ImGui::Checkbox("##visible", &visible)) {
      channels_.setVisible(k, visible);
    }
    ui::tooltip("Show or hide this channel");
    ImGui::SameLine();
    if (ImGui::SmallButton("Solo")) {
      channels_.solo(k);
    }
    ui::tooltip("Show this channel alone (again: every channel)");
    ImGui::SameLine();
    const std::string label = std::to_string(k) + ": " + c.name;
    if (ImGui::Selectable(label.c_str(), channels_.selected() == k)) {
      channels_.select(k, *doc_.volume, doc_.tf, editor_, doc_.histogram);
    }
    ui::tooltip("Edit this channel's transfer function");
    ImGui::PopID();
  }
  ImGui::TextDisabled("Mix: physical (additive and max: tfstudio render --mix)");
  if (!channelsNote_.empty()) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(ImVec4(1.0f, 0.75f, 0.3f, 1.0f), "%s", channelsNote_.c_str());
    ImGui::PopTextWrapPos();
  }
  ImGui::Separator();
}

}  // namespace tfs::app
