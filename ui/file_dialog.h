// An ImGui file browser for opening volumes and loading or saving presets.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace tfs::ui {

/// A typed path as a shell would read it: a leading `~` or `~/` is the home folder ($HOME), and
/// `$NAME` or `${NAME}` the environment variable's value. A variable that is not set, and `~user`,
/// stay as typed (the dialog then says the path does not exist).
std::string expandUserPath(const std::string& typed);

/// A "recent files" submenu (disabled when `paths` is empty); returns the path picked this
/// frame, or "".
std::string drawRecentMenu(const char* label, const std::vector<std::string>& paths);

class FileDialog {
 public:
  enum class Mode { Open, Save };

  /// Opens the dialog (drawn by draw()) in `dir`, titled `title`, listing files whose extension
  /// is in `extensions` (all when empty; lower case, with the dot).
  void open(const std::string& title, Mode mode, const std::filesystem::path& dir,
            std::vector<std::string> extensions, const std::string& fileName = "");
  bool isOpen() const { return open_; }
  /// Save mode: formats to choose from (label, extension); choosing one sets the name's
  /// extension. Call after open(); formatIndex() is the one chosen.
  struct Format {
    std::string label;
    std::string extension;
  };
  void setFormats(std::vector<Format> formats, int selected = 0);
  int formatIndex() const { return format_; }
  /// What Enter in the name field does with `typed` (a name, or a path relative to the folder;
  /// `~` and `$HOME` expand, expandUserPath): a folder is shown, a file chosen (true, with its
  /// path in `chosen`).
  bool submitName(const std::string& typed, std::string& chosen) {
    return goTo(typed, chosen, true);
  }
  /// What Enter in the path field does (a raw file then waits for its layout fields).
  bool submitPath(const std::string& typed, std::string& chosen) {
    return goTo(typed, chosen, false);
  }
  /// Open mode: offer "Open folder", which opens the folder selected in the list (one click
  /// selects a folder, a double click goes into it) or, with none selected, the folder shown.
  /// Call after open(); off for every dialog that opens single files.
  void allowFolders(bool on) { folders_ = on; }
  bool offersFolders() const { return mode_ == Mode::Open && folders_; }
  /// One click on an entry of the list (a folder's name ends in '/').
  void selectEntry(const std::string& name);
  /// What "Open folder" does: returns true with the folder's path in `chosen`.
  bool chooseFolder(std::string& chosen) const;
  /// The folder selected in the list ("" when none).
  const std::string& selectedFolder() const { return selectedDir_; }
  /// The folder shown (to remember per kind of file).
  const std::filesystem::path& folder() const { return dir_; }

  /// Draws the dialog; returns true on the frame the user confirms, with the path in `chosen`.
  bool draw(std::string& chosen);

  /// Raw-volume fields shown when the selected file ends in .raw (open mode).
  struct RawFields {
    int dims[3] = {256, 256, 256};
    int type = 0;  ///< 0 uint8, 1 int16, 2 uint16, 3 float32
    float spacing[3] = {1.0f, 1.0f, 1.0f};
    bool bigEndian = false;
  };
  RawFields raw;
  bool chosenIsRaw() const;

 private:
  void refresh();
  /// Enter in the path field: a folder is shown, a file chosen (returns true then).
  bool goTo(const std::string& typed, std::string& chosen, bool confirmRaw);
  void drawPathField(std::string& chosen, bool& confirmed);
  void drawEntries(std::string& chosen, bool& confirmed);
  void drawNameRow(std::string& chosen, bool& confirmed, bool& keepOpen);

  bool open_ = false;
  bool justOpened_ = false;
  std::string title_;
  Mode mode_ = Mode::Open;
  std::filesystem::path dir_;
  std::vector<std::string> extensions_;
  std::vector<std::filesystem::directory_entry> entries_;
  std::string fileName_;
  std::string selectedDir_;  ///< a folder of the list selected with one click
  bool folders_ = false;
  std::string error_;
  bool showAll_ = false;
  std::string pathText_;
  std::vector<Format> formats_;
  int format_ = 0;
};

}  // namespace tfs::ui
