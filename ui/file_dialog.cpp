// ImGui file browser.
#include "ui/file_dialog.h"

#include "renderer/core/text_util.h"

#include <imgui.h>

#include <algorithm>
#include <cstring>

#include "ui/tf_editor.h"

namespace tfs::ui {
namespace fs = std::filesystem;

void FileDialog::open(const std::string& title, Mode mode, const fs::path& dir,
                      std::vector<std::string> extensions, const std::string& fileName) {
  title_ = title;
  mode_ = mode;
  std::error_code ec;
  dir_ = fs::is_directory(dir, ec) ? fs::absolute(dir, ec) : fs::current_path(ec);
  extensions_ = std::move(extensions);
  fileName_ = fileName;
  error_.clear();
  open_ = true;
  justOpened_ = true;
  refresh();
}

void FileDialog::refresh() {
  entries_.clear();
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

bool FileDialog::chosenIsRaw() const { return detail::lowerExtension(fileName_) == ".raw"; }

bool FileDialog::draw(std::string& chosen) {
  if (!open_) {
    return false;
  }
  if (justOpened_) {
    ImGui::OpenPopup(title_.c_str());
    justOpened_ = false;
  }
  bool confirmed = false;
  ImGui::SetNextWindowSize(ImVec2(620, 460), ImGuiCond_Appearing);
  bool keepOpen = true;
  if (ImGui::BeginPopupModal(title_.c_str(), &keepOpen)) {
    if (ImGui::Button("Up")) {
      dir_ = dir_.parent_path();
      refresh();
    }
    tooltip("Parent folder");
    ImGui::SameLine();
    ImGui::TextUnformatted(dir_.string().c_str());
    if (ImGui::Checkbox("Show all files", &showAll_)) {
      refresh();
    }
    tooltip("List files of every type, not only the formats this dialog opens");
    const float listHeight = ImGui::GetContentRegionAvail().y -
                             ImGui::GetFrameHeightWithSpacing() * (chosenIsRaw() ? 5.0f : 2.0f);
    ImGui::BeginChild("entries", ImVec2(0, std::max(listHeight, 80.0f)), true);
    fs::path enter;
    for (const auto& e : entries_) {
      std::error_code ec;
      const bool isDir = e.is_directory(ec);
      const std::string name = e.path().filename().string() + (isDir ? "/" : "");
      if (ImGui::Selectable(name.c_str(), !isDir && name == fileName_,
                            ImGuiSelectableFlags_AllowDoubleClick)) {
        if (isDir) {
          if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) {
            enter = e.path();
          }
        } else {
          fileName_ = e.path().filename().string();
          if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left) && !chosenIsRaw()) {
            chosen = (dir_ / fileName_).string();
            confirmed = true;
          }
        }
      }
    }
    ImGui::EndChild();
    if (!enter.empty()) {
      dir_ = enter;
      refresh();
    }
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
    char name[512];
    std::snprintf(name, sizeof name, "%s", fileName_.c_str());
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x -
                            (mode_ == Mode::Open ? 260.0f : 160.0f));
    if (ImGui::InputText("##name", name, sizeof name)) {
      fileName_ = name;
    }
    tooltip("File name (or a full path)");
    ImGui::SameLine();
    if (ImGui::Button(mode_ == Mode::Open ? "Open" : "Save", ImVec2(70, 0)) && !fileName_.empty()) {
      const fs::path p(fileName_);
      chosen = p.is_absolute() ? p.string() : (dir_ / p).string();
      confirmed = true;
    }
    if (mode_ == Mode::Open) {
      ImGui::SameLine();
      if (ImGui::Button("Open folder")) {
        chosen = dir_.string();
        confirmed = true;
      }
      tooltip("Open the folder shown: a DICOM series or an extracted InVesalius project");
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel", ImVec2(70, 0))) {
      keepOpen = false;
    }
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
