// Scene files in the GUI: File > Open scene, Open recent scene, Save scene as (docs/contract.md
// §5). A scene opens only when its volume has landed, so a bad file or a volume that fails to load
// leaves the current view as it was.
#include <epoxy/gl.h>
// epoxy before GLFW
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "app/gui_app.h"
#include "app/user_folders.h"
#include "renderer/core/error.h"
#include "renderer/formats/scene/paraview_export.h"
#include "renderer/formats/tf/preset_io.h"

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
    if (scene.volume.labels) {
      // Resolved now, as the volume's path is: the scene's folder is known only here.
      SceneLabels& l = *scene.volume.labels;
      l.path = resolveSceneVolume(l.path, path);
      if (!l.tablePath.empty()) {
        l.tablePath = resolveSceneVolume(l.tablePath, path);
      }
    }
    startLoad(volume, raw, scene.volume.spacing);
    session_.pendingScene = std::move(scene);
    session_.pendingSceneSpec = volume;
    std::error_code ec;
    rememberRecent(p_.recentScenes, fs::absolute(path, ec).lexically_normal().string());
  } catch (const std::exception& e) {
    showError(e.what());  // nothing changes
  }
}

void App::restoreLastSession(const std::string& volume) {
  Scene restore;
  try {
    restore.tf = presetFromJson(p_.tf, "settings.json", "tf");
  } catch (const InputError& e) {
    std::cerr << "note: the last session's TF is not restored: " << e.what() << "\n";
    return;
  }
  restore.settings = doc_.settings;
  restore.camera = doc_.camera;
  if (p_.labels.is_object() && options_.labels.empty()) {
    // Read as a scene's volume.labels is; the map opens once the volume lands, and a map that
    // has gone is then reported as any label map that does not open.
    try {
      const nlohmann::json doc = {{"format", "tfstudio.scene"},
                                  {"version", 1},
                                  {"volume", {{"path", volume}, {"labels", p_.labels}}}};
      restore.volume.labels = sceneFromJson(doc, "settings.json").volume.labels;
    } catch (const InputError& e) {
      std::cerr << "note: the last session's labels are not restored: " << e.what() << "\n";
    }
  }
  if (p_.keyframes.is_object() && options_.animation.empty()) {
    try {
      keyframes_.take(animationFromJson(p_.keyframes, (configDir() / "settings.json").string()));
    } catch (const InputError& e) {
      std::cerr << "note: the last session's keyframes are not restored: " << e.what() << "\n";
    }
  }
  session_.pendingScene = std::move(restore);
  session_.pendingSceneSpec = volume;
}

void App::rememberSession() {
  p_.tf = presetToJson(doc_.tf);
  p_.labels = nullptr;
  if (doc_.labels) {
    Scene s = doc_.toScene("", 1, 1);
    s.volume.labels->path = keyframeVolumePath(doc_.labelsSpec);  // loads from anywhere
    p_.labels = sceneToJson(s)["volume"]["labels"];
  }
  p_.keyframes = keyframes_.empty() ? nlohmann::json()
                                    : animationToJson(keyframes_.saved(),
                                                      (configDir() / "settings.json").string());
  p_.settings = doc_.settings;
  p_.camera = doc_.camera;
  p_.fourViews = slices_.fourViews;
  p_.sliceWindow = slices_.grey;
  p_.labelFill = slices_.labelFill;
  p_.presetRange = presets_.presetRange;
  p_.labelOutline = slices_.labelOutline;
}

void App::applyScene(const Scene& scene) {
  // A default TF first: the scene's settings (its shading) then hold over the default's.
  if (!scene.tf && doc_.tfIsDefault) {
    chooseDefaultTf();
  }
  if (doc_.apply(scene)) {
    editor_.history.commit(doc_.tf);
  }
  if (scene.volume.labels && !labels_.pending) {
    // Opened by labelsAfterLoad once this returns (openScene resolved its paths); --labels
    // given beside the scene wins.
    labels_.pending = scene.volume.labels;
  }
  editor_.viewSet = false;
  changes_.force = true;
}

Scene App::currentScene(const std::string& sceneFile) const {
  // The view's size in pixels, so that the CLI renders the image the view shows.
  Scene scene = doc_.toScene(sceneFile, changes_.viewW, changes_.viewH);
  scene.volume.channels = channels_.toScene(doc_.tf);
  return scene;
}

void App::saveSceneTo(const std::string& path) {
  if (!doc_.volume) {
    throw InputError(path + ": no volume is open, so there is no view to save");
  }
  saveScene(currentScene(path), path);
  std::error_code ec;
  rememberRecent(p_.recentScenes, fs::absolute(path, ec).lexically_normal().string());
}

void App::autosave() {
  // A snapshot every quarter second at most; written once it has settled for a second.
  const double now = glfwGetTime();
  if (!session_.autosave || !doc_.volume || loading_.active() ||
      now - session_.lastSnapshot < 0.25) {
    return;
  }
  session_.lastSnapshot = now;
  try {
    const std::string file = session_.autosave->file().string();
    Scene s = currentScene(file);
    s.document["description"] = "TF Studio autosave (restored after a crash; deleted at exit)";
    session_.autosave->tick(now, sceneToJson(s).dump(1));
    std::string keyframes;  // none: no file
    if (!keyframes_.empty()) {
      keyframes =
          animationToJson(keyframes_.saved(), session_.keyframesAutosave->file().string()).dump(1);
    }
    session_.keyframesAutosave->tick(now, keyframes);
    session_.autosaveFailed = false;
  } catch (const std::exception& e) {
    if (!session_.autosaveFailed) {  // said once, not every tick
      std::cerr << "warning: autosave failed: " << e.what() << "\n";
      notices_.message = std::string("autosave failed: ") + e.what();
      notices_.messageUntil = now + 6.0;
      session_.autosaveFailed = true;
    }
  }
}

bool App::restoreCrashedSession() {
  if (!session_.crashed) {
    return false;
  }
  // The autosave is a configuration file: read as settings.json is, and checked as a scene,
  // before anything changes; a bad one is moved aside and the session starts as usual.
  const fs::path file = session_.crashed->file;
  const fs::path keyframes = session_.crashed->animation;
  session_.crashed.reset();
  std::string note;
  std::optional<nlohmann::json> doc = readConfigJson(file, note);
  if (doc) {
    try {
      (void)sceneFromJson(*doc, file.string());
    } catch (const InputError& e) {
      std::error_code ec;
      fs::rename(file, file.string() + ".bad", ec);
      note = std::string(e.what()) + "; moved aside to " + file.string() + ".bad";
      doc.reset();
    }
  }
  if (!doc) {
    std::cerr << "warning: the autosave is not restored: " << note << "\n";
    notices_.configNote = "the autosave is not restored: " + note;
    if (!keyframes.empty()) {
      restoreKeyframes(keyframes);  // they hold scenes of their own
    }
    return false;
  }
  session_.restoringFrom = file;
  openScene(file.string());
  if (!keyframes.empty()) {
    restoreKeyframes(keyframes);
  }
  return true;
}

fs::path App::sceneFolder() const {
  return dialogFolder("scene", p_.recentScenes.empty()
                                   ? fs::current_path()
                                   : fs::path(p_.recentScenes.front()).parent_path());
}

void App::openSceneDialog() {
  dialogs_.purpose = Dialogs::Purpose::OpenScene;
  const fs::path start = sceneFolder();
  dialogs_.dialog.open("Open scene", ui::FileDialog::Mode::Open, start, {".json"});
}

void App::openSaveSceneDialog() {
  dialogs_.purpose = Dialogs::Purpose::SaveScene;
  const fs::path start = sceneFolder();
  std::string name = "view";
  if (doc_.volume && doc_.volumeSpec.rfind("synthetic:", 0) != 0) {
    name = fs::path(doc_.volumeSpec).stem().string();
  }
  dialogs_.dialog.open("Save scene", ui::FileDialog::Mode::Save, start, {".json"},
                       name + ".scene.json");
}

void App::drawSceneMenuItems() {
  if (ImGui::MenuItem("Open scene...")) {
    openSceneDialog();
  }
  if (const std::string recent = ui::drawRecentMenu("Open recent scene", p_.recentScenes);
      !recent.empty()) {
    openScene(recent);
  }
  if (ImGui::MenuItem("Save scene as...", nullptr, false, doc_.volume != nullptr)) {
    openSaveSceneDialog();
  }
  if (ImGui::MenuItem("Export for ParaView...", nullptr, false, doc_.volume != nullptr)) {
    dialogs_.purpose = Dialogs::Purpose::ExportParaView;
    dialogs_.dialog.open("Export for ParaView (a pvpython script)", ui::FileDialog::Mode::Save,
                         dialogFolder("paraview", fs::current_path()), {".py"}, "view.py");
  }
}

void App::exportParaViewTo(const std::string& path) {
  if (!doc_.volume) {
    throw InputError(path + ": no volume is open, so there is no view to export");
  }
  ParaViewView view;
  view.volume = doc_.volume.get();
  view.raw = doc_.volumeRaw;
  view.tf = doc_.tf;
  view.settings = doc_.settings;
  view.camera = doc_.camera;
  view.width = std::max(1, changes_.viewW);
  view.height = std::max(1, changes_.viewH);
  exportParaView(view, path);
  say("wrote " + path + " (render it with: pvbatch " + path + " IMAGE.png)", 5.0);
}

}  // namespace tfs::app
