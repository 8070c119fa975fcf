// The soak driver's actions.
#include "app/soak_driver.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "renderer/render/setting_fields.h"

namespace tfs::app {

std::vector<std::string> soakVolumes() {
  std::vector<std::string> v = {"synthetic:marschner-lobb:48", "synthetic:sphere:40",
                                "synthetic:constant:24,16,8:0.5", "synthetic:marschner-lobb:64"};
  if (const char* dir = std::getenv("TFS_SAMPLES_DIR"); dir != nullptr) {
    for (const char* name : {"stent.npz", "ch2.nii.gz"}) {
      const std::string path = std::string(dir) + "/" + name;
      if (std::filesystem::exists(path)) {
        v.push_back(path);
      }
    }
  }
  return v;
}

SoakDriver::SoakDriver(std::vector<std::string> volumes, std::uint32_t seed)
    : volumes_(std::move(volumes)), rng_(seed) {}

void SoakDriver::editTf(Document& doc, ui::TfHistory& history,
                        const std::vector<PresetEntry>& presets) {
  TransferFunction& tf = doc.tf;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto index = [this](std::size_t lo, std::size_t hi) {
    return std::uniform_int_distribution<std::size_t>(lo, hi)(rng_);
  };
  const double r = unit(rng_);
  if (r < 0.4 && !tf.opacity.empty()) {  // drag a point
    auto& p = tf.opacity[index(0, tf.opacity.size() - 1)];
    p.alpha = std::clamp(p.alpha + (unit(rng_) - 0.5) * 0.2, 0.0, 1.0);
  } else if (r < 0.6) {  // add one
    const auto [lo, hi] = pointSpan(tf);
    OpacityPoint p;
    p.x = lo + unit(rng_) * (hi - lo);
    p.alpha = unit(rng_);
    tf.opacity.push_back(p);
    std::sort(tf.opacity.begin(), tf.opacity.end(),
              [](const OpacityPoint& a, const OpacityPoint& b) { return a.x < b.x; });
  } else if (r < 0.75 && tf.opacity.size() > 2) {  // remove one
    tf.opacity.erase(tf.opacity.begin() +
                     static_cast<std::ptrdiff_t>(index(1, tf.opacity.size() - 2)));
  } else if (r < 0.85 && !presets.empty()) {  // apply a preset
    tf = presets[index(0, presets.size() - 1)].tf;
  } else {
    if (r < 0.93) {
      history.undo(tf);
    } else {
      history.redo(tf);
    }
    tf.markChanged();
    return;
  }
  tf.markChanged();
  doc.tfIsDefault = false;
  history.commit(tf);
}

void SoakDriver::flipSetting(RenderSettings& s) {
  // Any switch or choice of the field table (a new one is soaked without a line here), or the
  // step.
  std::vector<const Field<RenderSettings>*> flippable;
  for (const auto& f : renderFields()) {
    if (f.type == FieldType::Switch || f.type == FieldType::Choice) {
      flippable.push_back(&f);
    }
  }
  const std::size_t pick = std::uniform_int_distribution<std::size_t>(0, flippable.size())(rng_);
  if (pick == flippable.size()) {
    s.step = std::clamp(s.step * std::uniform_real_distribution<double>(0.5, 1.5)(rng_), 0.25, 2.0);
    return;
  }
  const Field<RenderSettings>& f = *flippable[pick];
  const FieldValue v = f.get(s);
  if (const bool* on = std::get_if<bool>(&v)) {
    f.set(s, !*on);
  } else {
    const auto& name = std::get<std::string>(v);
    const auto it = std::find(f.names.begin(), f.names.end(), name);
    const auto next = it == f.names.end() || it + 1 == f.names.end() ? f.names.begin() : it + 1;
    f.set(s, *next);
  }
}

SoakDriver::Step SoakDriver::step(double now, Document& doc, CompareState& compare,
                                  ui::TfHistory& history, const std::vector<PresetEntry>& presets) {
  ++actions_;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double r = unit(rng_);
  Camera& c = doc.camera;
  if (r < 0.45) {
    editTf(doc, history, presets);
  } else if (r < 0.7) {  // the camera, as a drag would move it
    c.azimuth = std::fmod(c.azimuth + (unit(rng_) - 0.5) * 40.0, 360.0);
    c.elevation = std::clamp(c.elevation + (unit(rng_) - 0.5) * 20.0, -89.0, 89.0);
    c.zoom = std::clamp(c.zoom * (0.8 + 0.4 * unit(rng_)), 0.3, 5.0);
  } else if (r < 0.88) {
    flipSetting(doc.settings);
  } else if (r < 0.9) {
    compare.enabled = !compare.enabled;
  } else if (!volumes_.empty() && (r < 0.91 || now - lastLoad_ > 20.0)) {  // another volume
    lastLoad_ = now;
    ++loads_;
    return {volumes_[static_cast<std::size_t>(loads_) % volumes_.size()]};
  }
  return {};
}

}  // namespace tfs::app
