#include "app/preset_shelf.h"

#include <algorithm>
#include <array>
#include <iostream>

#include "app/persist.h"
#include "app/tf_argument.h"

namespace tfs::app {
namespace fs = std::filesystem;

bool PresetShelf::rescanUser(const fs::path& dir, double now, bool force) {
  // Re-parse only when the folder's listing changed; a listing is cheap, parsing is not.
  if (!force && now - lastScan_ < 2.0) {
    return false;
  }
  lastScan_ = now;
  std::string stamp;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    std::error_code ec2;
    stamp += e.path().filename().string() + ":" + std::to_string(e.file_size(ec2)) + ":" +
             std::to_string(e.last_write_time(ec2).time_since_epoch().count()) + ";";
  }
  if (!force && stamp == dirStamp_) {
    return false;
  }
  dirStamp_ = stamp;
  userErrors_.clear();
  user_ = scanPresetDir(dir, userErrors_);
  return true;
}

bool PresetShelf::listFile(const std::string& path, TfImport& imp,
                           std::vector<std::string>& recent) {
  if (imp.tfs.size() <= 1) {
    return false;
  }
  std::vector<PresetEntry> entries;
  entries.reserve(imp.tfs.size());
  for (auto& t : imp.tfs) {
    PresetEntry e;
    e.name = t.name;
    e.path = path + "#" + t.name;
    auto kind = t.extra.find("tfstudio.kind");
    e.colormapOnly = kind != t.extra.end() && kind->second == "\"colormap\"";
    e.tf = std::move(t);
    entries.push_back(std::move(e));
  }
  std::erase_if(imported_, [&](const auto& f) { return f.first == path; });
  imported_.emplace_back(path, std::move(entries));
  rememberRecent(recent, path);
  return true;
}

void PresetShelf::reimport(std::vector<std::string>& recent) {
  // Oldest first, so that each re-import puts the list back in its order (newest first).
  std::vector<std::string> files = recent;
  std::reverse(files.begin(), files.end());
  recent.clear();
  for (const std::string& file : files) {
    try {
      TfImport imp = importTransferFunctions(file, {0, 0, 0});
      listFile(file, imp, recent);
    } catch (const std::exception& e) {
      std::cerr << "note: the preset file " << file << " is no longer listed: " << e.what() << "\n";
    }
  }
}

std::vector<ui::BrowserItem> PresetShelf::items() const {
  std::vector<ui::BrowserItem> items;
  items.reserve(builtIn_.size() + user_.size());
  for (const auto& e : builtIn_) {
    items.push_back({&e, "built-in"});
  }
  for (const auto& e : user_) {
    items.push_back({&e, "yours"});
  }
  for (const auto& [file, entries] : imported_) {
    for (const auto& e : entries) {
      items.push_back({&e, fs::path(file).filename().string()});
    }
  }
  return items;
}

PresetShelf::Loaded PresetShelf::load(const std::string& path, Document& doc,
                                      std::vector<std::string>& recent) {
  const std::array<int, 3> dims = doc.volume ? doc.volume->dims : std::array<int, 3>{0, 0, 0};
  const double gradientMax = doc.volume ? doc.gradientMax : 0.0;
  // A file of many maps goes into the browser, each map listed, none applied: the user picks one
  // (loading the first would be a guess).
  std::error_code ec;
  if (fs::is_regular_file(path, ec)) {
    TfImport imp = importTransferFunctions(path, dims, gradientMax);
    const std::size_t n = imp.tfs.size();
    if (n > 1) {
      importNotes = imp.warnings;
      listFile(path, imp, recent);
      browser.source = fs::path(path).filename().string();
      browser.filter.clear();
      selectTab = true;
      return {true, n};
    }
  }
  std::vector<std::string> warnings;
  TransferFunction tf = loadTfArgument(path, &warnings, dims, gradientMax);
  for (const auto& w : warnings) {
    std::cerr << "note: " << path << ": " << w << "\n";
  }
  if (presetRange) {
    usePresetRange(tf);
  }
  importNotes = warnings;
  doc.tf = std::move(tf);
  doc.tf.markChanged();
  if (doc.tf.shading) {
    doc.settings.shading = *doc.tf.shading;  // a preset made with shading brings it along
  }
  doc.tfIsDefault = false;
  lastPath = path;
  return {false, 1};
}

void PresetShelf::apply(const PresetEntry& entry, Document& doc) {
  const double lo = doc.volume ? doc.volume->range[0] : 0.0;
  const double hi = doc.volume ? doc.volume->range[1] : 1.0;
  PresetEntry atRange = entry;
  if (presetRange && usePresetRange(atRange.tf)) {
    if (entry.colormapOnly) {
      // The colours at the values the file gives, in the TF's own space.
      doc.tf.color.clear();
      for (const ColorPoint& p : atRange.tf.color) {
        doc.tf.color.push_back({doc.tf.toTfX(p.x, lo, hi), p.rgb});
      }
      doc.tf.markChanged();
    } else {
      doc.tf = atRange.tf;
      doc.tf.markChanged();
    }
  } else {
    applyPreset(entry, doc.tf, lo, hi);
  }
  if (!entry.colormapOnly && entry.tf.shading) {
    doc.settings.shading = *entry.tf.shading;
  }
  doc.tfIsDefault = false;
  lastPath = entry.path;
}

}  // namespace tfs::app
