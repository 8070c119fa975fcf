// The GUI's presets as one controller: the built-in ones, the user's folder (rescanned when its
// listing changes), files of many maps listed under their names (and re-imported at the next
// start), the browser's state and the notes of the last import. It knows nothing of windows, so
// tests drive it without a display; App draws it (gui_presets.cpp).
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "app/document.h"
#include "renderer/formats/tf/preset_library.h"
#include "renderer/formats/tf/tf_formats.h"
#include "ui/preset_browser.h"

namespace tfs::app {

class PresetShelf {
 public:
  PresetShelf() : builtIn_(builtInPresets()) {}

  const std::vector<PresetEntry>& builtIn() const { return builtIn_; }
  const std::vector<PresetEntry>& user() const { return user_; }
  /// The user's files that did not load ("file: problem").
  const std::vector<std::string>& userErrors() const { return userErrors_; }

  /// Re-reads the user's folder `dir` when forced, or when `now` (seconds) is two seconds past
  /// the last look and the folder's listing (names, sizes, times) changed. True when it re-read.
  bool rescanUser(const std::filesystem::path& dir, double now, bool force);

  /// A file of many maps into the browser under its name (replacing an earlier listing of it),
  /// remembered in `recent` for the next start; false (nothing listed) when it holds one map.
  bool listFile(const std::string& path, TfImport& imp, std::vector<std::string>& recent);
  /// The files of the last session (`recent`, newest first) listed again, quietly: one that moved
  /// or broke is dropped from `recent` (with a note on stderr).
  void reimport(std::vector<std::string>& recent);

  /// Every preset the browser shows, built-in first, then the user's, then each file's.
  std::vector<ui::BrowserItem> items() const;

  /// What `load` did.
  struct Loaded {
    bool listed = false;   ///< a file of many maps went into the browser; the TF is unchanged
    std::size_t maps = 0;  ///< how many it held
  };
  /// Loads a TF file, or a preset by name or file stem, into `doc` (its shading too, when the
  /// preset brings one); a file of many maps is listed instead. Throws on an error, and then
  /// `doc` is as it was. The caller commits the new TF to the editor's history.
  Loaded load(const std::string& path, Document& doc, std::vector<std::string>& recent);
  /// Puts the browser's entry in `doc` over the volume's range.
  void apply(const PresetEntry& entry, Document& doc);

  /// ParaView maps at the values their files give ("use preset range", --tf-range preset) rather
  /// than stretched over the data (ParaView's default); for what `load` and `apply` take.
  bool presetRange = false;

  std::string lastPath;                  ///< the preset or file the TF came from
  std::vector<std::string> importNotes;  ///< what the last import approximated
  ui::PresetBrowserState browser;
  bool selectTab = false;  ///< the Presets tab comes to the front at the next frame

 private:
  std::vector<PresetEntry> builtIn_;
  std::vector<PresetEntry> user_;
  std::vector<std::string> userErrors_;
  double lastScan_ = -1e9;
  std::string dirStamp_;
  /// Files of many maps the user loaded (Slicer's presets.xml, ParaView's ColorMaps.json).
  std::vector<std::pair<std::string, std::vector<PresetEntry>>> imported_;
};

}  // namespace tfs::app
