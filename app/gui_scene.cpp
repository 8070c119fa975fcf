// Scene files in the GUI: File > Open scene, Open recent scene, Save scene as (DESIGN.md §5). A
// scene opens only when its volume has landed, so a bad file or a volume that fails to load
// leaves the current view as it was.
#include <imgui.h>

#include <algorithm>
#include <filesystem>

#include "app/gui_app.h"
#include "renderer/core/error.h"

namespace tfs::app {
namespace fs = std::filesystem;

void App::openScene(const std::string& path, const std::string& volumeOverride) {
  try {
    Scene scene = loadScene(path);
    std::string volume = volumeOverride;
    std::optional<RawSpec> raw;
    if (volume.empty()) {
      if (scene.volume.path.empty()) {
        throw InputError(path + ": volume.path: missing (the scene names no volume)");
      }
      volume = resolveSceneVolume(scene.volume.path, path);
      raw = scene.volume.raw;
    }
    loading_.start(volume, raw);
    pendingScene_ = std::move(scene);
    pendingSceneSpec_ = volume;
    std::error_code ec;
    rememberRecent(p_.recentScenes, fs::absolute(path, ec).lexically_normal().string());
  } catch (const std::exception& e) {
    showError(e.what());  // nothing changes
  }
}

void App::applyScene(const Scene& scene) {
  if (scene.tf) {
    tf_ = *scene.tf;
    tf_.markChanged();
    tfIsDefault_ = false;
    editor_.history.commit(tf_);
  } else if (tfIsDefault_) {
    chooseDefaultTf();
  }
  p_.settings = scene.settings;
  p_.camera = scene.camera;
  editor_.viewSet = false;
  sceneDocument_ = scene.document;
  forceInvalidate_ = true;
}

void App::saveSceneTo(const std::string& path) {
  if (!volume_) {
    throw InputError(path + ": no volume is open, so there is no view to save");
  }
  Scene s;
  s.document = sceneDocument_;
  s.volume.path = sceneRelativeVolume(volumeSpec_, path);
  s.volume.raw = volumeRaw_;
  s.tf = tf_;
  s.settings = p_.settings;
  s.camera = p_.camera;
  // The view's size in pixels, so that the CLI renders the image the view shows.
  s.width = std::max(1, lastViewW_);
  s.height = std::max(1, lastViewH_);
  saveScene(s, path);
  std::error_code ec;
  rememberRecent(p_.recentScenes, fs::absolute(path, ec).lexically_normal().string());
}

fs::path App::sceneFolder() const {
  return dialogFolder("scene", p_.recentScenes.empty()
                                   ? fs::current_path()
                                   : fs::path(p_.recentScenes.front()).parent_path());
}

void App::openSceneDialog() {
  dialogPurpose_ = DialogPurpose::OpenScene;
  const fs::path start = sceneFolder();
  dialog_.open("Open scene", ui::FileDialog::Mode::Open, start, {".json"});
}

void App::openSaveSceneDialog() {
  dialogPurpose_ = DialogPurpose::SaveScene;
  const fs::path start = sceneFolder();
  std::string name = "view";
  if (volume_ && volumeSpec_.rfind("synthetic:", 0) != 0) {
    name = fs::path(volumeSpec_).stem().string();
  }
  dialog_.open("Save scene", ui::FileDialog::Mode::Save, start, {".json"}, name + ".scene.json");
}

void App::drawSceneMenuItems() {
  if (ImGui::MenuItem("Open scene...")) {
    openSceneDialog();
  }
  if (const std::string recent = ui::drawRecentMenu("Open recent scene", p_.recentScenes);
      !recent.empty()) {
    openScene(recent);
  }
  if (ImGui::MenuItem("Save scene as...", nullptr, false, volume_ != nullptr)) {
    openSaveSceneDialog();
  }
}

}  // namespace tfs::app
