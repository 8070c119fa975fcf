// Built-in and user presets.
#include "renderer/formats/tf/preset_library.h"

#include <algorithm>
#include <cctype>
#include <optional>

#include "renderer/core/text_util.h"

#include "renderer/core/error.h"
#include "renderer/core/resources.h"
#include "renderer/formats/tf/preset_io.h"

namespace tfs {
namespace fs = std::filesystem;

namespace {
PresetEntry makeEntry(TransferFunction tf, std::string path, bool builtIn, std::string stem) {
  PresetEntry e;
  e.name = tf.name;
  e.stem = std::move(stem);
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
    out.push_back(makeEntry(std::move(tf), "", true, fs::path(name).stem().string()));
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
      out.push_back(makeEntry(loadPreset(entry.path().string()), entry.path().string(), false,
                              entry.path().stem().string()));
    } catch (const Error& e) {
      errors.emplace_back(e.what());
    }
  }
  std::sort(out.begin(), out.end(),
            [](const PresetEntry& a, const PresetEntry& b) { return a.name < b.name; });
  return out;
}

namespace {
/// Letters to change, insert or delete to turn `a` into `b` (Levenshtein).
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) {
    row[j] = j;
  }
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

/// The words of a name or stem: letters and digits, lower case ("CT skin + bone" -> ct skin bone).
std::vector<std::string> wordsOf(const std::string& s) {
  std::vector<std::string> out;
  std::string word;
  for (const char c : detail::lower(s) + " ") {
    if (std::isalnum(static_cast<unsigned char>(c)) != 0) {
      word += c;
    } else if (!word.empty()) {
      out.push_back(word);
      word.clear();
    }
  }
  return out;
}

/// How far `text` is from `entry` (smaller is nearer; 0 shares every word).
std::size_t distanceTo(const PresetEntry& entry, const std::string& text) {
  const std::string t = detail::lower(text);
  std::size_t best =
      std::min(editDistance(t, detail::lower(entry.name)), editDistance(t, entry.stem));
  const std::vector<std::string> mine = wordsOf(entry.name + " " + entry.stem);
  std::size_t missing = 0;
  for (const std::string& w : wordsOf(text)) {
    missing += std::find(mine.begin(), mine.end(), w) == mine.end() ? 1 : 0;
  }
  if (!wordsOf(text).empty() && missing < wordsOf(text).size()) {
    best = std::min(best, missing);  // a word in common
  }
  return best;
}
}  // namespace

PresetLookup findPreset(const std::vector<PresetEntry>& entries, const std::string& text) {
  PresetLookup out;
  const std::string t = detail::lower(detail::trim(text));
  for (const PresetEntry& e : entries) {
    if (detail::lower(e.name) == t) {
      out.entry = &e;
      return out;
    }
  }
  for (const PresetEntry& e : entries) {
    if (!e.stem.empty() && detail::lower(e.stem) == t) {
      out.entry = &e;
      return out;
    }
  }
  std::vector<std::pair<std::size_t, const PresetEntry*>> ranked;
  const std::size_t limit = std::max<std::size_t>(2, t.size() / 3);
  for (const PresetEntry& e : entries) {
    if (const std::size_t d = distanceTo(e, text); d <= limit) {
      ranked.emplace_back(d, &e);
    }
  }
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (std::size_t i = 0; i < ranked.size() && i < 5; ++i) {
    out.near.push_back(ranked[i].second);
  }
  return out;
}

std::string presetNameForFile(const std::string& path) {
  const fs::path p(path);
  return p.extension() == ".json" ? p.stem().string() : p.filename().string();
}

std::string presetSource(const PresetEntry& entry) {
  return entry.builtIn ? std::string("built-in") : entry.path;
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

/// The centre of the histogram's fullest bin: most often the background.
double modeOf(const Histogram& h) {
  if (h.counts.empty()) {
    return h.lo;
  }
  const auto fullest = std::max_element(h.counts.begin(), h.counts.end()) - h.counts.begin();
  return h.lo + (h.hi - h.lo) * (static_cast<double>(fullest) + 0.5) /
                    static_cast<double>(h.counts.size());
}

/// The sphere's signed distance shown as its surface: a thin bright shell where it is 0, shaded.
TransferFunction sphereSurface(double lo, double hi) {
  TransferFunction tf;
  tf.name = "sphere surface";
  const double w = std::max((hi - lo) / 40.0, 1e-6);
  tf.color = {{lo, glm::dvec3(0.3, 0.6, 1.0)},
              {-w, glm::dvec3(0.3, 0.6, 1.0)},
              {0.0, glm::dvec3(1.0, 0.85, 0.5)},
              {hi, glm::dvec3(1.0, 0.85, 0.5)}};
  tf.opacity = {{lo, 0.0}, {-w, 0.0}, {0.0, 0.6}, {w, 0.0}, {hi, 0.0}};
  tf.shading = Shading{};
  tf.shading->enabled = true;  // a lit surface reads as a ball, not a disc
  return tf;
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
  if (volume.source.rfind("synthetic:sphere", 0) == 0 && volume.range[0] < 0.0 &&
      volume.range[1] > 0.0) {
    return {sphereSurface(volume.range[0], volume.range[1]),
            "the sphere's surface, where its signed distance is 0"};
  }
  double lo = percentile(histogram, 0.01);
  double hi = percentile(histogram, 0.99);
  if (!(hi > lo)) {
    lo = volume.range[0];
    hi = volume.range[1];
  }
  // The most common value is the background; where it lies in the upper half of the values (a
  // distance field, an inverted scan), a ramp rising toward it would fill the box, so the ramp
  // falls to it instead and the structure at the low end shows.
  const double mode = modeOf(histogram);
  if (mode > 0.5 * (lo + hi) && mode > lo) {
    TransferFunction tf;
    tf.name = "default ramp";
    tf.color = {{lo, glm::dvec3(1.0)}, {mode, glm::dvec3(0.0)}};
    tf.opacity = {{lo, 0.5}, {mode, 0.0}};
    return {tf, "grey ramp falling from the 1 % value to the most common one (the background)"};
  }
  return {TransferFunction::defaultRamp(lo, hi), "grey ramp over the 1-99 % range of the values"};
}

void applyPreset(const PresetEntry& entry, TransferFunction& tf, double lo, double hi) {
  if (!entry.colormapOnly) {
    tf = entry.tf;
    tf.markChanged();
    return;
  }
  // Spread the colour map over the data's value range (in the TF's own space), as ParaView
  // rescales a colour map to the data: spread over the opacity's points, a part of it fell
  // outside the data and was never seen.
  double a = tf.toTfX(lo, lo, hi);
  double b = tf.toTfX(hi, lo, hi);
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
