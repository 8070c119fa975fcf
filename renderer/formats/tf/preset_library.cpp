// Built-in and user presets.
#include "renderer/formats/tf/preset_library.h"

#include <algorithm>
#include <optional>

#include "renderer/core/error.h"
#include "renderer/core/resources.h"
#include "renderer/formats/tf/preset_io.h"

namespace tfs {
namespace fs = std::filesystem;

namespace {
PresetEntry makeEntry(TransferFunction tf, std::string path, bool builtIn) {
  PresetEntry e;
  e.name = tf.name;
  e.path = std::move(path);
  e.builtIn = builtIn;
  auto it = tf.extra.find("tfstudio.kind");
  e.colormapOnly = it != tf.extra.end() && it->second == "\"colormap\"";
  e.tf = std::move(tf);
  return e;
}
}  // namespace

std::vector<PresetEntry> builtInPresets() {
  std::vector<PresetEntry> out;
  for (const auto& [name, content] : resources()) {
    if (!name.ends_with(".json")) {
      continue;
    }
    // Built-in presets are checked by the tests; a broken one is a build defect.
    TransferFunction tf =
        presetFromJson(nlohmann::json::parse(content), "built-in preset " + std::string(name));
    out.push_back(makeEntry(std::move(tf), "", true));
  }
  std::sort(out.begin(), out.end(), [](const PresetEntry& a, const PresetEntry& b) {
    return a.colormapOnly != b.colormapOnly ? !a.colormapOnly : a.name < b.name;
  });
  return out;
}

std::vector<PresetEntry> scanPresetDir(const fs::path& dir, std::vector<std::string>& errors) {
  std::vector<PresetEntry> out;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    return out;
  }
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (!entry.is_regular_file(ec) || entry.path().extension() != ".json") {
      continue;
    }
    try {
      out.push_back(makeEntry(loadPreset(entry.path().string()), entry.path().string(), false));
    } catch (const Error& e) {
      errors.emplace_back(e.what());
    }
  }
  std::sort(out.begin(), out.end(),
            [](const PresetEntry& a, const PresetEntry& b) { return a.name < b.name; });
  return out;
}

namespace {
/// The data value below which `fraction` of the histogram's voxels lie.
double percentile(const Histogram& h, double fraction) {
  std::uint64_t total = 0;
  for (auto c : h.counts) {
    total += c;
  }
  if (total == 0 || h.counts.empty()) {
    return fraction < 0.5 ? h.lo : h.hi;
  }
  const auto want = static_cast<double>(total) * fraction;
  double seen = 0.0;
  for (std::size_t i = 0; i < h.counts.size(); ++i) {
    seen += static_cast<double>(h.counts[i]);
    if (seen >= want) {
      return h.lo +
             (h.hi - h.lo) * static_cast<double>(i + 1) / static_cast<double>(h.counts.size());
    }
  }
  return h.hi;
}
}  // namespace

DefaultChoice defaultTransferFunction(const Volume& volume, const Histogram& histogram,
                                      const std::vector<PresetEntry>& builtIns) {
  auto builtIn = [&](const char* name) -> const PresetEntry* {
    for (const auto& p : builtIns) {
      if (p.name == name) {
        return &p;
      }
    }
    return nullptr;
  };
  auto pick = [&](const char* name, const std::string& reason) -> std::optional<DefaultChoice> {
    if (const PresetEntry* p = builtIn(name)) {
      TransferFunction tf = p->tf;
      tf.markChanged();
      return DefaultChoice{tf, std::string(name) + " (" + reason + ")"};
    }
    return std::nullopt;
  };
  std::optional<DefaultChoice> choice;
  const bool integers = volume.type != VoxelType::Float32;
  if (volume.source.rfind("synthetic:marschner-lobb", 0) == 0) {
    choice = pick("Marschner-Lobb band", "the Marschner-Lobb test signal");
  } else if (volume.modality == "CT") {
    choice = pick("CT skin + bone", "modality CT");
  } else if (integers && volume.range[0] <= -900.0 && volume.range[1] >= 1000.0) {
    choice = pick("CT skin + bone", "a Hounsfield-like value range");
  } else if (volume.modality == "MR") {
    choice = pick("MRI head", "modality MR");
  }
  if (choice) {
    return *choice;
  }
  double lo = percentile(histogram, 0.01);
  double hi = percentile(histogram, 0.99);
  if (!(hi > lo)) {
    lo = volume.range[0];
    hi = volume.range[1];
  }
  return {TransferFunction::defaultRamp(lo, hi), "grey ramp over the 1-99 % range of the values"};
}

void applyPreset(const PresetEntry& entry, TransferFunction& tf, double lo, double hi) {
  if (!entry.colormapOnly) {
    tf = entry.tf;
    tf.markChanged();
    return;
  }
  // Spread the colour map over what the current TF covers (in its own space).
  double a = lo;
  double b = hi;
  if (tf.space == TfSpace::Normalized) {
    a = 0.0;
    b = 1.0;
  }
  if (tf.opacity.size() >= 2) {
    a = tf.opacity.front().x;
    b = tf.opacity.back().x;
  }
  if (!(b > a)) {
    b = a + 1.0;
  }
  tf.color.clear();
  for (const auto& p : entry.tf.color) {
    tf.color.push_back({a + p.x * (b - a), p.rgb});
  }
  tf.markChanged();
}

}  // namespace tfs
