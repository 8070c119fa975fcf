// The ray caster's side of the physical mix of channels: a caster lends its channel's texture and
// table to another's rays (docs/model.md, Channels).
#include <algorithm>
#include <string>
#include <utility>

#include "renderer/core/error.h"
#include "renderer/gpu/ray_caster.h"
#include "renderer/render/classification.h"
#include "renderer/render/table_lookup.h"

namespace tfs {

void RayCaster::checkMix(const RenderSettings& settings) const {
  const char* what = nullptr;
  if (layout_.bricked) {
    what = "a volume stored in bricks";
  } else if (tableGradient_) {
    what = "a TF by value and gradient (2D)";
  } else if (preIntegrated(settings)) {
    what = "pre-integrated classification";
  } else if (settings.shadows.enabled && settings.mode == RenderMode::Composite) {
    what = "shadows";
  }
  if (what != nullptr) {
    throw InputError(std::string("channels: the physical mix of several visible channels does not "
                                 "yet carry ") +
                     what + " (show one channel, or use --mix additive)");
  }
}

RayCaster::MixInput RayCaster::mixInput(const TransferFunction& tf,
                                        const RenderSettings& settings) {
  if (!volumeTex_) {
    throw InputError("channels: a channel has no volume");
  }
  updateTable(tf, settings);
  checkMix(settings);
  MixInput in;
  in.volume = volumeTex_.id();
  in.table = tableTex_.id();
  in.tableMap = tableMapping(tableDomain(), texToData_[0], texToData_[1], tableSize_);
  in.texToData = texToData_[0];
  in.dims = dims_;
  in.leaps = leapCache_.current();
  return in;
}

void RayCaster::updateMixOccupancy() {
  std::vector<const void*> key{leapCache_.current().get()};
  for (const MixInput& c : mix_) {
    // A fused channel's blocks are not this grid's: no leaps through it.
    key.push_back(c.fused ? nullptr : c.leaps.get());
  }
  if (std::find(key.begin(), key.end(), nullptr) != key.end()) {
    mixSkipping_ = false;  // a channel without leaps: no block is known to be empty
    return;
  }
  if (mixSkipping_ && key == mixLeapsKey_) {
    return;
  }
  const std::vector<std::uint8_t>& own = *leapCache_.current();
  std::vector<std::uint8_t> occupied(own.size());
  for (std::size_t b = 0; b < own.size(); ++b) {
    bool any = own[b] == 0;
    for (const MixInput& c : mix_) {
      any = any || (b < c.leaps->size() && (*c.leaps)[b] == 0);
    }
    occupied[b] = any ? 1 : 0;
  }
  const std::vector<std::uint8_t> leaps = blockLeaps(occupied, blocks_.blocks);
  mixOccupancy_ = gl::createBuffer();
  glNamedBufferStorage(
      mixOccupancy_.id(),
      static_cast<GLsizeiptr>(std::max<std::size_t>((leaps.size() + 3) / 4 * 4, 4)), nullptr,
      GL_DYNAMIC_STORAGE_BIT);
  glNamedBufferSubData(mixOccupancy_.id(), 0, static_cast<GLsizeiptr>(leaps.size()), leaps.data());
  mixLeapsKey_ = std::move(key);
  mixSkipping_ = true;
}

void RayCaster::setMixChannels(std::vector<MixInput> channels) {
  if (channels.size() > 3) {
    throw InputError("channels: at most 4 channels mix in one ray");
  }
  for (const MixInput& c : channels) {
    if (!c.fused && c.dims != dims_) {
      throw InputError("channels: a channel's grid is not the volume's");
    }
  }
  mix_ = std::move(channels);
  if (mix_.empty()) {
    mixSkipping_ = false;
    mixPacked_ = 0;
  }
}

void RayCaster::setMixPacked(GLuint texture, int own, std::array<int, 3> components) {
  mixPacked_ = texture;
  mixPick_ = {own, components[0], components[1], components[2]};
}

void RayCaster::mixUniforms(FrameUniforms& u) const {
  u.pick = mixPick_;
  for (std::size_t i = 0; i < mix_.size(); ++i) {
    const glm::dvec3& m = mix_[i].tableMap;
    u.channelMap[i] = {static_cast<float>(m.x), static_cast<float>(m.y), static_cast<float>(m.z),
                       0.0f};
    u.channelGrad[i] = mix_[i].fused ? 0.0f : static_cast<float>(mix_[i].texToData / texToData_[0]);
    for (std::size_t c = 0; c < 4; ++c) {
      for (std::size_t row = 0; row < 4; ++row) {
        u.channelMatrix[i][c * 4 + row] = static_cast<float>(
            mix_[i].toChannel[static_cast<glm::length_t>(c)][static_cast<glm::length_t>(row)]);
      }
    }
  }
}

void RayCaster::bindMix() const {
  for (std::size_t i = 0; i < mix_.size(); ++i) {
    glBindTextureUnit(16 + static_cast<GLuint>(i), mix_[i].volume);
    glBindTextureUnit(19 + static_cast<GLuint>(i), mix_[i].table);
  }
  if (!mix_.empty() && mixPacked_ != 0) {
    glBindTextureUnit(22, mixPacked_);
  }
}

}  // namespace tfs
