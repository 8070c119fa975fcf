// ImGui file browser.
#include "ui/file_dialog.h"

#include "renderer/core/text_util.h"

#include <imgui.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "ui/key_bindings.h"
#include "ui/tf_editor.h"

namespace tfs::ui {
namespace fs = std::filesystem;

std::string expandUserPath(const std::string& typed) {
  std::string out;
  std::size_t i = 0;
  if (!typed.empty() && typed[0] == '~' && (typed.size() == 1 || typed[1] == '/')) {
    const char* home = std::getenv("HOME");
    if (home != nullptr && *home != '\0') {
      out = home;
      i = 1;
    }
  }
  while (i < typed.size()) {
    const char c = typed[i];
    const bool braced = c == '$' && i + 1 < typed.size() && typed[i + 1] == '{';
    std::size_t start = i + (braced ? 2 : 1);
    std::size_t end = start;
    auto isNameChar = [&](std::size_t k) {
      const auto ch = static_cast<unsigned char>(typed[k]);
      return std::isalnum(ch) != 0 || ch == '_';
    };
    while (c == '$' && end < typed.size() && isNameChar(end)) {
      ++end;
    }
    const bool closed = !braced || (end < typed.size() && typed[end] == '}');
    const char* value = (c == '$' && end > start && closed)
                            ? std::getenv(typed.substr(start, end - start).c_str())
                            : nullptr;
    if (value == nullptr) {
      out += c;
      ++i;
      continue;
    }
    out += value;
    i = end + (braced ? 1 : 0);
  }
  return out;
}

void FileDialog::open(const std::string& title, Mode mode, const fs::path& dir,
                      std::vector<std::string> extensions, const std::string& fileName) {
  title_ = title;
  mode_ = mode;
  std::error_code ec;
  dir_ = fs::is_directory(dir, ec) ? fs::absolute(dir, ec) : fs::current_path(ec);
  extensions_ = std::move(extensions);
  fileName_ = fileName;
  selectedDir_.clear();
  folders_ = false;
  error_.clear();
  formats_.clear();
  format_ = 0;
  open_ = true;
  justOpened_ = true;
  refresh();
}

void FileDialog::refresh() {
  entries_.clear();
  selectedDir_.clear();
  error_.clear();
  std::error_code ec;
  for (const auto& e :
       fs::directory_iterator(dir_, fs::directory_options::skip_permission_denied, ec)) {
    const std::string name = e.path().filename().string();
    if (name.empty() || name[0] == '.') {
      continue;
    }
    std::error_code ec2;
    const bool isDir = e.is_directory(ec2);
    if (!isDir && !showAll_ && !extensions_.empty() &&
        std::find(extensions_.begin(), extensions_.end(),
                  detail::lowerExtension(e.path().string())) == extensions_.end()) {
      continue;
    }
    entries_.push_back(e);
  }
  if (ec) {
    error_ = dir_.string() + ": " + ec.message();
  }
  std::sort(entries_.begin(), entries_.end(),
            [](const fs::directory_entry& a, const fs::directory_entry& b) {
              std::error_code e1;
              std::error_code e2;
              const bool da = a.is_directory(e1);
              const bool db = b.is_directory(e2);
              if (da != db) {
                return da;
              }
              return a.path().filename() < b.path().filename();
            });
}

void FileDialog::selectEntry(const std::string& name) {
  if (!name.empty() && name.back() == '/') {
    selectedDir_ = name.substr(0, name.size() - 1);
  } else {
    fileName_ = name;
    selectedDir_.clear();
  }
}

bool FileDialog::chooseFolder(std::string& chosen) const {
  chosen = (selectedDir_.empty() ? dir_ : (dir_ / selectedDir_).lexically_normal()).string();
  return true;
}

bool FileDialog::chosenIsRaw() const { return detail::lowerExtension(fileName_) == ".raw"; }

std::string drawRecentMenu(const char* label, const std::vector<std::string>& paths) {
  std::string chosen;
  if (ImGui::BeginMenu(label, !paths.empty())) {
    for (const auto& path : paths) {
      if (ImGui::MenuItem(path.c_str())) {
        chosen = path;
      }
    }
    ImGui::EndMenu();
  }
  return chosen;
}

void FileDialog::setFormats(std::vector<Format> formats, int selected) {
  formats_ = std::move(formats);
  format_ = formats_.empty() ? 0 : std::clamp(selected, 0, static_cast<int>(formats_.size()) - 1);
}

namespace {

/// Tab in the path field completes the last component to the longest prefix the folder's entries
/// share.
int completePath(ImGuiInputTextCallbackData* data) {
  if (data->EventFlag != ImGuiInputTextFlags_CallbackCompletion) {
    return 0;
  }
  const fs::path typed(
      expandUserPath(std::string(data->Buf, static_cast<std::size_t>(data->BufTextLen))));
  const fs::path folder = typed.has_filename() ? typed.parent_path() : typed;
  const std::string stem = typed.has_filename() ? typed.filename().string() : "";
  std::string common;
  bool first = true;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(folder, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(stem, 0) != 0 || (stem.empty() && name[0] == '.')) {
      continue;
    }
    const std::string full = name + (e.is_directory(ec) ? "/" : "");
    if (first) {
      common = full;
      first = false;
    } else {
      std::size_t n = 0;
      while (n < common.size() && n < full.size() && common[n] == full[n]) {
        ++n;
      }
      common.resize(n);
    }
  }
  if (!first && common.size() > stem.size()) {
    const std::string completed = (folder / common).string();
    data->DeleteChars(0, data->BufTextLen);
    data->InsertChars(0, completed.c_str());
  }
  return 0;
}

}  // namespace

bool FileDialog::goTo(const std::string& typed, std::string& chosen, bool confirmRaw) {
  std::error_code ec;
  fs::path p(expandUserPath(typed));
  if (p.is_relative()) {
    p = dir_ / p;
  }
  p = p.lexically_normal();
  if (fs::is_directory(p, ec)) {
    dir_ = p;
    pathText_ = dir_.string();
    refresh();
    return false;
  }
  if (mode_ == Mode::Save || fs::exists(p, ec)) {
    dir_ = p.parent_path();
    fileName_ = p.filename().string();
    pathText_ = dir_.string();
    refresh();
    if (confirmRaw || !chosenIsRaw()) {  // a raw file waits for its fields, unless confirmed
      chosen = p.string();
      return true;
    }
    return false;
  }
  error_ = p.string() + ": no such file or folder";
  return false;
}

void FileDialog::drawPathField(std::string& chosen, bool& confirmed) {
  if (ImGui::Button("Up")) {
    dir_ = dir_.parent_path();
    refresh();
  }
  tooltip("Parent folder");
  ImGui::SameLine();
  if (!ImGui::IsItemActive() && pathText_.rfind(dir_.string(), 0) != 0) {
    pathText_ = dir_.string();
  }
  char path[1024];
  std::snprintf(path, sizeof path, "%s", pathText_.c_str());
  ImGui::SetNextItemWidth(-1.0f);
  const bool enter = ImGui::InputText(
      "##path", path, sizeof path,
      ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_CallbackCompletion, completePath);
  pathText_ = path;
  tooltip("The folder: type a path (Tab completes, Enter goes there or opens the file)");
  if (enter) {
    confirmed = goTo(pathText_, chosen, false);
  }
}

void FileDialog::drawEntries(std::string& chosen, bool& confirmed) {
  const float rows = chosenIsRaw() ? 5.0f : 2.0f;
  const float listHeight =
      ImGui::GetContentRegionAvail().y - ImGui::GetFrameHeightWithSpacing() * rows;
  // An opaque list: the panels behind must not show through it.
  ImGui::PushStyleColor(ImGuiCol_ChildBg, ImGui::GetStyleColorVec4(ImGuiCol_WindowBg));
  ImGui::BeginChild("entries", ImVec2(0, std::max(listHeight, 80.0f)), true);
  fs::path enter;
  for (const auto& e : entries_) {
    std::error_code ec;
    const bool isDir = e.is_directory(ec);
    const std::string name = e.path().filename().string() + (isDir ? "/" : "");
    const bool selected = isDir ? name == selectedDir_ + "/" : name == fileName_;
    if (ImGui::Selectable(name.c_str(), selected, ImGuiSelectableFlags_AllowDoubleClick)) {
      selectEntry(name);
      if (isDir) {
        if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) {
          enter = e.path();
        }
      } else {
        if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left) && !chosenIsRaw()) {
          chosen = (dir_ / fileName_).string();
          confirmed = true;
        }
      }
    }
  }
  ImGui::EndChild();
  ImGui::PopStyleColor();
  if (!enter.empty()) {
    dir_ = enter;
    refresh();
  }
}

void FileDialog::drawNameRow(std::string& chosen, bool& confirmed, bool& keepOpen) {
  if (mode_ == Mode::Save && !formats_.empty()) {
    std::vector<const char*> labels;
    labels.reserve(formats_.size());
    for (const auto& f : formats_) {
      labels.push_back(f.label.c_str());
    }
    ImGui::SetNextItemWidth(260.0f);
    if (ImGui::Combo("Format", &format_, labels.data(), static_cast<int>(labels.size()))) {
      const std::string& ext = formats_[static_cast<std::size_t>(format_)].extension;
      const fs::path name(fileName_.empty() ? "untitled" : fileName_);
      fileName_ = name.stem().string() + ext;
    }
  }
  char name[512];
  std::snprintf(name, sizeof name, "%s", fileName_.c_str());
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - (offersFolders() ? 260.0f : 160.0f));
  const bool enter =
      ImGui::InputText("##name", name, sizeof name, ImGuiInputTextFlags_EnterReturnsTrue);
  fileName_ = name;
  tooltip("File name (or a path); Enter opens or saves it, a folder's name goes into it");
  ImGui::SameLine();
  const bool button = ImGui::Button(mode_ == Mode::Open ? "Open" : "Save", ImVec2(70, 0));
  if ((enter || button) && !fileName_.empty()) {
    confirmed = goTo(fileName_, chosen, true);
    if (!confirmed && fs::is_directory(dir_)) {
      fileName_.clear();  // it named a folder: now shown
    }
  }
  if (offersFolders()) {
    ImGui::SameLine();
    if (ImGui::Button("Open folder")) {
      confirmed = chooseFolder(chosen);
    }
    tooltip(selectedDir_.empty()
                ? "Open the folder shown as one volume: a DICOM series, an image stack or an "
                  "extracted InVesalius project"
                : "Open the selected folder as one volume: a DICOM series, an image stack or an "
                  "extracted InVesalius project");
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel", ImVec2(70, 0)) || actionPressed(Action::Cancel)) {
    keepOpen = false;
  }
}

bool FileDialog::draw(std::string& chosen) {
  if (!open_) {
    return false;
  }
  if (justOpened_) {
    ImGui::OpenPopup(title_.c_str());
    justOpened_ = false;
    pathText_ = dir_.string();
  }
  bool confirmed = false;
  // A fixed place, centred, every time it opens.
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.5f),
                          ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(ImVec2(640, 460), ImGuiCond_Appearing);
  ImGui::SetNextWindowBgAlpha(1.0f);
  bool keepOpen = true;
  if (ImGui::BeginPopupModal(title_.c_str(), &keepOpen)) {
    drawPathField(chosen, confirmed);
    if (ImGui::Checkbox("Show all files", &showAll_)) {
      refresh();
    }
    tooltip("List files of every type, not only the formats this dialog opens");
    drawEntries(chosen, confirmed);
    if (!error_.empty()) {
      ImGui::TextColored(ImVec4(1, 0.4f, 0.3f, 1), "%s", error_.c_str());
    }
    if (mode_ == Mode::Open && chosenIsRaw()) {
      ImGui::InputInt3("Dimensions", raw.dims);
      tooltip("Voxels along x, y, z (x fastest in the file)");
      const char* types[] = {"uint8", "int16", "uint16", "float32"};
      ImGui::Combo("Type", &raw.type, types, 4);
      tooltip("Voxel type of the raw data");
      ImGui::InputFloat3("Spacing", raw.spacing);
      tooltip("Voxel size along x, y, z (e.g. mm)");
      ImGui::SameLine();
      ImGui::Checkbox("Big-endian", &raw.bigEndian);
    }
    drawNameRow(chosen, confirmed, keepOpen);
    if (confirmed || !keepOpen) {
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
  if (confirmed || !keepOpen) {
    open_ = false;
  }
  return confirmed;
}

}  // namespace tfs::ui
