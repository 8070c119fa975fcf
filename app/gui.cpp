// The GUI frame loop: input, panels, progressive rendering, compare view, loading, persistence.
// GLFW and the ImGui backends live here; the widgets are in ui/, the rendering in renderer/.
#include "app/gui.h"

#include <epoxy/gl.h>
// GLFW after epoxy: epoxy provides the GL declarations.
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <future>
#include <iostream>
#include <memory>
#include <optional>

#include "app/persist.h"
#include "app/user_folders.h"
#include "renderer/core/error.h"
#include "renderer/formats/tf/preset_io.h"
#include "renderer/formats/tf/tf_formats.h"
#include "renderer/formats/volume/volume_loader.h"
#include "renderer/gl/headless_context.h"
#include "renderer/image/image_io.h"
#include "renderer/render/progressive_view.h"
#include "renderer/render/ray_caster.h"
#include "renderer/tf/preset_library.h"
#include "ui/file_dialog.h"
#include "ui/settings_panel.h"
#include "ui/tf_editor.h"

namespace tfs::app {
namespace fs = std::filesystem;

namespace {

constexpr const char* kDefaultVolume = "synthetic:marschner-lobb:128";
const std::vector<std::string> kVolumeExtensions = {".nrrd", ".nhdr", ".nii",   ".nii.gz",
                                                    ".hdr",  ".mha",  ".mhd",   ".npy",
                                                    ".npz",  ".dcm",  ".plist", ".raw"};
constexpr double kFrameBudgetMs = 40.0;

struct Loaded {
  Volume volume;
  Histogram histogram;
};

struct Loading {
  std::string spec;
  std::shared_ptr<LoadControl> control;
  std::future<Loaded> result;
  std::chrono::steady_clock::time_point started;
};

const char* kShortcuts[][2] = {
    {"Left drag (view)", "orbit"},
    {"Right drag / wheel (view)", "zoom"},
    {"Middle drag (view)", "pan"},
    {"R", "reset the camera"},
    {"1 / 2", "look from +x / -x"},
    {"3 / 4", "look from +y (down) / -y"},
    {"5 / 6", "look from +z / -z"},
    {"Click canvas", "add an opacity point"},
    {"Click colour bar", "add a colour stop"},
    {"Drag point", "move it (end points keep their x)"},
    {"Right-click point", "delete it"},
    {"Delete / Backspace", "delete the selected point"},
    {"Arrows (Shift: x10)", "nudge the selected point"},
    {"Double-click stop / Enter", "colour picker"},
    {"Wheel / middle drag (canvas)", "zoom / pan the TF range"},
    {"Ctrl+Z", "undo TF edit"},
    {"Ctrl+Shift+Z / Ctrl+Y", "redo"},
    {"Ctrl+O", "open a volume"},
    {"Ctrl+S", "save the preset"},
    {"F12", "screenshot"},
    {"Drop a file on the window", "open it"},
};

class App {
 public:
  App(GLFWwindow* window, GuiOptions options, Persisted persisted, std::string glRenderer)
      : window_(window),
        options_(std::move(options)),
        p_(std::move(persisted)),
        glRenderer_(std::move(glRenderer)) {
    presets_ = builtInPresets();
    rescanUserPresets();
    if (!options_.frameLog.empty()) {
      frameLog_.reset(std::fopen(options_.frameLog.c_str(), "w"));
    }
  }

  int run();
  /// Starts loading `volume`; loads `tfPath` too when given (errors shown, or fatal in screenshot
  /// mode).
  void initialLoad(const std::string& volume, const std::string& tfPath) {
    startLoad(volume);
    if (!tfPath.empty()) {
      loadPresetFile(tfPath);
      if (showError_ && !options_.screenshot.empty()) {
        std::cerr << "error: " << error_ << "\n";
        exitCode_ = 2;
        glfwSetWindowShouldClose(window_, GLFW_TRUE);
      }
    }
  }
  void onDrop(const std::string& path) { pendingDrop_ = path; }

 private:
  // volume and TF
  void startLoad(const std::string& spec, const std::optional<RawSpec>& raw = std::nullopt);
  void pollLoad();
  void chooseDefaultTf();
  void loadPresetFile(const std::string& path);
  void rescanUserPresets();

  // frame parts
  void openVolumeDialog();
  void openSavePresetDialog();
  void drawMenu();
  void drawLeftPanel();
  void drawEditorPanel();
  void drawStatusBar();
  void drawPopups();
  void handleViewInput();
  void renderView();
  void saveScreenshot(const std::string& path);

  GLFWwindow* window_;
  GuiOptions options_;
  Persisted p_;
  std::string glRenderer_;

  RayCaster caster_;
  ProgressiveView viewA_;
  ProgressiveView viewB_;
  std::optional<gl::OffscreenTarget> heat_;
  std::shared_ptr<Volume> volume_;
  Histogram histogram_;
  TransferFunction tf_;
  bool tfIsDefault_ = true;
  ui::TfEditorState editor_;
  std::vector<PresetEntry> presets_;
  std::vector<PresetEntry> userPresets_;
  std::vector<std::string> presetErrors_;
  double lastPresetScan_ = 0.0;
  std::string presetPath_;

  std::optional<Loading> loading_;
  std::string pendingDrop_;
  std::string error_;
  bool showError_ = false;
  bool showShortcuts_ = false;
  bool showAbout_ = false;
  std::string message_;
  double messageUntil_ = 0.0;
  ui::FileDialog dialog_;
  enum class DialogPurpose {
    None,
    OpenVolume,
    LoadPreset,
    SavePreset,
    ExportTf
  } dialogPurpose_ = DialogPurpose::None;

  // change tracking
  std::uint64_t lastTfVersion_ = 0;
  RenderSettings lastSettings_;
  Camera lastCamera_;
  ui::CompareState lastCompare_;
  int lastViewW_ = 0;
  int lastViewH_ = 0;
  bool forceInvalidate_ = true;
  bool cameraDragging_ = false;

  // layout (ImGui coordinates) of the view
  float viewX_ = 0, viewY_ = 0, viewW_ = 1, viewH_ = 1;
  double frameMs_ = 0.0;
  int fullFrames_ = 0;
  bool wantScreenshot_ = false;
  int exitCode_ = 0;
  std::unique_ptr<FILE, int (*)(FILE*)> frameLog_{nullptr, &std::fclose};
};

void App::rescanUserPresets() {
  presetErrors_.clear();
  userPresets_ = scanPresetDir(userPresetDir(), presetErrors_);
  lastPresetScan_ = glfwGetTime();
}

void App::startLoad(const std::string& spec, const std::optional<RawSpec>& raw) {
  if (loading_) {
    loading_->control->cancel = true;
  }
  Loading l;
  l.spec = spec;
  l.control = std::make_shared<LoadControl>();
  l.started = std::chrono::steady_clock::now();
  auto control = l.control;
  l.result = std::async(std::launch::async, [spec, raw, control] {
    Loaded out;
    out.volume = loadVolume(spec, raw, control.get());
    out.histogram = computeHistogram(out.volume, 512);
    return out;
  });
  loading_ = std::move(l);
}

void App::chooseDefaultTf() {
  // A preset that matches the volume: the band for the Marschner-Lobb signal, else the ramp.
  if (volume_ && volume_->source.rfind("synthetic:marschner-lobb", 0) == 0) {
    for (const auto& p : presets_) {
      if (p.name == "Marschner-Lobb band") {
        tf_ = p.tf;
        tf_.markChanged();
        tfIsDefault_ = true;
        return;
      }
    }
  }
  tf_ = TransferFunction::defaultRamp(volume_ ? volume_->range[0] : 0.0,
                                      volume_ ? volume_->range[1] : 1.0);
  tfIsDefault_ = true;
}

void App::pollLoad() {
  if (!loading_ ||
      loading_->result.wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
    return;
  }
  Loading l = std::move(*loading_);
  loading_.reset();
  try {
    Loaded loaded = l.result.get();
    auto v = std::make_shared<Volume>(std::move(loaded.volume));
    caster_.setVolume(*v);  // throws when the GPU cannot take it: the old volume stays
    volume_ = v;
    histogram_ = std::move(loaded.histogram);
    if (tfIsDefault_) {
      chooseDefaultTf();
    }
    editor_.viewSet = false;
    forceInvalidate_ = true;
    if (l.spec.rfind("synthetic:", 0) != 0) {
      p_.lastVolume = l.spec;
    }
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - l.started).count();
    message_ = "loaded " + l.spec + " in " + std::to_string(s).substr(0, 5) + " s";
    messageUntil_ = glfwGetTime() + 4.0;
  } catch (const LoadCancelled&) {
    message_ = "load cancelled";
    messageUntil_ = glfwGetTime() + 3.0;
  } catch (const std::exception& e) {
    error_ = e.what();
    showError_ = true;
    if (!options_.screenshot.empty()) {
      std::cerr << "error: " << e.what() << "\n";
      exitCode_ = 2;
      glfwSetWindowShouldClose(window_, GLFW_TRUE);
    }
  }
}

void App::loadPresetFile(const std::string& path) {
  try {
    std::vector<std::string> warnings;
    tf_ = loadAnyTransferFunction(path, &warnings,
                                  volume_ ? volume_->dims : std::array<int, 3>{0, 0, 0});
    for (const auto& w : warnings) {
      std::cerr << "note: " << path << ": " << w << "\n";
    }
    tf_.markChanged();
    tfIsDefault_ = false;
    presetPath_ = path;
    editor_.history.commit(tf_);
    message_ = "loaded preset " + path;
    messageUntil_ = glfwGetTime() + 3.0;
  } catch (const std::exception& e) {
    error_ = e.what();  // the current TF stays
    showError_ = true;
  }
}

// The menu and the shortcuts open the same dialogs, from one place each.
void App::openVolumeDialog() {
  dialogPurpose_ = DialogPurpose::OpenVolume;
  dialog_.open("Open volume", ui::FileDialog::Mode::Open,
               p_.lastVolume.empty() ? fs::current_path() : fs::path(p_.lastVolume).parent_path(),
               kVolumeExtensions);
}

void App::openSavePresetDialog() {
  dialogPurpose_ = DialogPurpose::SavePreset;
  std::error_code ec;
  fs::create_directories(userPresetDir(), ec);
  dialog_.open("Save preset", ui::FileDialog::Mode::Save, userPresetDir(), {".json"},
               tf_.name + ".json");
}

void App::drawMenu() {
  if (!ImGui::BeginMainMenuBar()) {
    return;
  }
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("Open volume...", "Ctrl+O")) {
      openVolumeDialog();
    }
    if (ImGui::MenuItem("Load preset...")) {
      dialogPurpose_ = DialogPurpose::LoadPreset;
      dialog_.open("Load preset", ui::FileDialog::Mode::Open, userPresetDir(),
                   {".json", ".vp", ".xml", ".itf", ".tfi", ".1dt"});
    }
    ui::tooltip(
        "tfstudio presets, ParaView colour maps (.json), Slicer (.vp, presets.xml), Inviwo (.itf), "
        "Voreen (.tfi), ImageVis3D (.1dt)");
    if (ImGui::MenuItem("Export TF...")) {
      dialogPurpose_ = DialogPurpose::ExportTf;
      dialog_.open("Export transfer function (.json ParaView, .1dt ImageVis3D)",
                   ui::FileDialog::Mode::Save, fs::current_path(), {".json", ".1dt"},
                   tf_.name + ".1dt");
    }
    if (ImGui::MenuItem("Save preset as...", "Ctrl+S")) {
      openSavePresetDialog();
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Screenshot", "F12")) {
      wantScreenshot_ = true;
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Quit")) {
      glfwSetWindowShouldClose(window_, GLFW_TRUE);
    }
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    if (ImGui::MenuItem("Reset camera", "R")) {
      p_.camera = Camera{};
    }
    if (ImGui::MenuItem("Fit TF range")) {
      editor_.viewSet = false;
    }
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Help")) {
    if (ImGui::MenuItem("Shortcuts")) {
      showShortcuts_ = true;
    }
    if (ImGui::MenuItem("About")) {
      showAbout_ = true;
    }
    ImGui::EndMenu();
  }
  ImGui::EndMainMenuBar();
}

void App::drawLeftPanel() {
  const ImGuiIO& io = ImGui::GetIO();
  const float top = ImGui::GetFrameHeight();
  const float statusH = ImGui::GetFrameHeight();
  ImGui::SetNextWindowPos(ImVec2(0, top), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(p_.leftPanelWidth, io.DisplaySize.y - top - statusH),
                           ImGuiCond_Always);
  ImGui::Begin("Settings", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoTitleBar);
  if (volume_) {
    ImGui::Text("%s", volume_->source.c_str());
    ImGui::TextDisabled("%d x %d x %d %s, spacing %.3g x %.3g x %.3g", volume_->dims[0],
                        volume_->dims[1], volume_->dims[2], voxelTypeName(volume_->type),
                        volume_->spacing.x, volume_->spacing.y, volume_->spacing.z);
    ImGui::TextDisabled("values %.6g .. %.6g", volume_->range[0], volume_->range[1]);
  }
  if (loading_) {
    ImGui::ProgressBar(loading_->control->progress, ImVec2(-80, 0),
                       ("loading " + fs::path(loading_->spec).filename().string()).c_str());
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) {
      loading_->control->cancel = true;
    }
    ui::tooltip("Stop loading; the current volume stays");
  }
  if (ImGui::CollapsingHeader("Render settings", ImGuiTreeNodeFlags_DefaultOpen)) {
    ui::drawRenderSettings(p_.settings, tf_);
  }
  if (ImGui::CollapsingHeader("Compare", ImGuiTreeNodeFlags_DefaultOpen)) {
    ui::drawCompare(p_.compare);
  }
  if (ImGui::CollapsingHeader("Camera")) {
    ui::drawCamera(p_.camera);
  }
  if (ImGui::CollapsingHeader("Presets", ImGuiTreeNodeFlags_DefaultOpen)) {
    if (glfwGetTime() - lastPresetScan_ > 2.0) {
      rescanUserPresets();
    }
    auto list = [&](const std::vector<PresetEntry>& entries) {
      for (const auto& e : entries) {
        const std::string label =
            e.name + (e.colormapOnly ? "  (colour map)" : "") + "##" + e.path + e.name;
        if (ImGui::Selectable(label.c_str(), false)) {
          const double lo = volume_ ? volume_->range[0] : 0.0;
          const double hi = volume_ ? volume_->range[1] : 1.0;
          applyPreset(e, tf_, lo, hi);
          tfIsDefault_ = false;
          presetPath_ = e.path;
          editor_.history.commit(tf_);
        }
        ui::tooltip(e.colormapOnly ? "Colour map: replaces only the colour curve, spread over the "
                                     "opacity curve's range"
                                   : (e.builtIn ? "Built-in preset" : e.path.c_str()));
      }
    };
    ImGui::TextDisabled("built-in");
    list(presets_);
    ImGui::TextDisabled("yours (%s)", userPresetDir().string().c_str());
    if (userPresets_.empty()) {
      ImGui::TextDisabled("  none yet: File > Save preset as...");
    }
    list(userPresets_);
    for (const auto& e : presetErrors_) {
      ImGui::TextColored(ImVec4(1, 0.5f, 0.3f, 1), "%s", e.c_str());
    }
  }
  const float w = ImGui::GetWindowSize().x;
  if (std::abs(w - p_.leftPanelWidth) > 0.5f) {
    p_.leftPanelWidth = std::clamp(w, 240.0f, io.DisplaySize.x * 0.6f);
  }
  ImGui::End();
}

void App::drawEditorPanel() {
  const ImGuiIO& io = ImGui::GetIO();
  const float statusH = ImGui::GetFrameHeight();
  const float x = p_.leftPanelWidth;
  ImGui::SetNextWindowPos(ImVec2(x, io.DisplaySize.y - statusH - p_.editorHeight),
                          ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(io.DisplaySize.x - x, p_.editorHeight), ImGuiCond_Always);
  ImGui::Begin("Transfer function", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse);
  char name[256];
  std::snprintf(name, sizeof name, "%s", tf_.name.c_str());
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 12.0f);
  if (ImGui::InputText("Name", name, sizeof name)) {
    tf_.name = name;
  }
  ui::tooltip("Preset name, saved with it");
  ImGui::SameLine();
  int space = tf_.space == TfSpace::Data ? 0 : 1;
  ImGui::TextDisabled(space == 0 ? "x in data units" : "x normalised over the value range");
  ui::TfEditorInput in;
  in.histogram = volume_ ? &histogram_ : nullptr;
  in.rangeLo = volume_ ? volume_->range[0] : 0.0;
  in.rangeHi = volume_ ? volume_->range[1] : 1.0;
  in.canvasHeight = std::max(
      60.0f, ImGui::GetContentRegionAvail().y - 4.0f * ImGui::GetFrameHeightWithSpacing() - 30.0f);
  if (ui::drawTfEditor(tf_, editor_, in)) {
    tfIsDefault_ = false;
  }
  const float h = ImGui::GetWindowSize().y;
  if (std::abs(h - p_.editorHeight) > 0.5f) {
    p_.editorHeight = std::clamp(h, 180.0f, io.DisplaySize.y * 0.7f);
  }
  ImGui::End();
}

void App::drawStatusBar() {
  const ImGuiIO& io = ImGui::GetIO();
  const float h = ImGui::GetFrameHeight();
  ImGui::SetNextWindowPos(ImVec2(0, io.DisplaySize.y - h), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(io.DisplaySize.x, h), ImGuiCond_Always);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(6, 2));
  ImGui::Begin("##status", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                   ImGuiWindowFlags_NoBringToFrontOnFocus);
  const ProgressiveStatus& st = viewA_.status();
  char quality[160];
  if (st.complete) {
    std::snprintf(quality, sizeof quality, "full %dx%d, step %.3g", st.width, st.height,
                  p_.settings.step);
  } else if (st.rowsDone > 0) {
    std::snprintf(quality, sizeof quality, "refining %d%% of %dx%d, step %.3g",
                  100 * st.rowsDone / std::max(st.height, 1), st.width, st.height,
                  p_.settings.step);
  } else {
    std::snprintf(quality, sizeof quality, "preview %dx%d, step %.3g",
                  st.width / std::max(st.previewDivisor, 1),
                  st.height / std::max(st.previewDivisor, 1), st.previewStep);
  }
  ImGui::Text("frame %.1f ms | pass %.1f ms | %s | %s", frameMs_, st.lastPassMs, quality,
              glRenderer_.c_str());
  if (glfwGetTime() < messageUntil_) {
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(0.6f, 0.9f, 0.6f, 1), " | %s", message_.c_str());
  }
  ImGui::End();
  ImGui::PopStyleVar();
}

void App::drawPopups() {
  if (showError_) {
    ImGui::OpenPopup("Error");
    showError_ = false;
  }
  if (ImGui::BeginPopupModal("Error", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 40.0f);
    ImGui::TextUnformatted(error_.c_str());
    ImGui::PopTextWrapPos();
    ImGui::TextDisabled("Nothing was changed: the current volume and transfer function stay.");
    if (ImGui::Button("OK", ImVec2(120, 0))) {
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
  if (showShortcuts_) {
    ImGui::SetNextWindowSize(ImVec2(460, 0), ImGuiCond_Appearing);
    if (ImGui::Begin("Shortcuts", &showShortcuts_)) {
      if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg)) {
        for (const auto& row : kShortcuts) {
          ImGui::TableNextRow();
          ImGui::TableNextColumn();
          ImGui::TextUnformatted(row[0]);
          ImGui::TableNextColumn();
          ImGui::TextUnformatted(row[1]);
        }
        ImGui::EndTable();
      }
    }
    ImGui::End();
  }
  if (showAbout_) {
    if (ImGui::Begin("About TF Studio", &showAbout_, ImGuiWindowFlags_AlwaysAutoResize)) {
      ImGui::TextUnformatted(
          "TF Studio: an exact emission-absorption ray caster with a TF editor.");
      ImGui::Text("GL: %s", glRenderer_.c_str());
      ImGui::Text("Settings: %s", configDir().string().c_str());
    }
    ImGui::End();
  }
  std::string chosen;
  if (dialog_.draw(chosen)) {
    switch (dialogPurpose_) {
      case DialogPurpose::OpenVolume: {
        std::optional<RawSpec> raw;
        if (dialog_.chosenIsRaw()) {
          RawSpec r;
          r.dims = {dialog_.raw.dims[0], dialog_.raw.dims[1], dialog_.raw.dims[2]};
          const VoxelType types[] = {VoxelType::UInt8, VoxelType::Int16, VoxelType::UInt16,
                                     VoxelType::Float32};
          r.type = types[std::clamp(dialog_.raw.type, 0, 3)];
          r.spacing = {dialog_.raw.spacing[0], dialog_.raw.spacing[1], dialog_.raw.spacing[2]};
          r.bigEndian = dialog_.raw.bigEndian;
          raw = r;
        }
        startLoad(chosen, raw);
        break;
      }
      case DialogPurpose::LoadPreset:
        loadPresetFile(chosen);
        break;
      case DialogPurpose::SavePreset:
        try {
          std::string path = chosen;
          if (fs::path(path).extension() != ".json") {
            path += ".json";
          }
          savePreset(tf_, path);
          presetPath_ = path;
          rescanUserPresets();
          message_ = "saved " + path;
          messageUntil_ = glfwGetTime() + 3.0;
        } catch (const std::exception& e) {
          error_ = e.what();
          showError_ = true;
        }
        break;
      case DialogPurpose::ExportTf:
        try {
          exportTransferFunction(tf_, chosen, volume_ ? volume_->range[0] : 0.0,
                                 volume_ ? volume_->range[1] : 1.0);
          message_ = "exported " + chosen;
          messageUntil_ = glfwGetTime() + 3.0;
        } catch (const std::exception& e) {
          error_ = e.what();
          showError_ = true;
        }
        break;
      case DialogPurpose::None:
        break;
    }
    dialogPurpose_ = DialogPurpose::None;
  }
}

void App::handleViewInput() {
  ImGuiIO& io = ImGui::GetIO();
  const ImVec2 m = io.MousePos;
  const bool inView =
      m.x >= viewX_ && m.x < viewX_ + viewW_ && m.y >= viewY_ && m.y < viewY_ + viewH_;
  Camera& cam = p_.camera;
  if (!io.WantCaptureMouse && inView) {
    if (ImGui::IsMouseClicked(ImGuiMouseButton_Left) ||
        ImGui::IsMouseClicked(ImGuiMouseButton_Right) ||
        ImGui::IsMouseClicked(ImGuiMouseButton_Middle)) {
      cameraDragging_ = true;
    }
    if (io.MouseWheel != 0.0f) {
      cam.zoom =
          std::clamp(cam.zoom * std::pow(1.1, static_cast<double>(io.MouseWheel)), 0.05, 50.0);
    }
  }
  if (cameraDragging_) {
    if (!ImGui::IsMouseDown(ImGuiMouseButton_Left) && !ImGui::IsMouseDown(ImGuiMouseButton_Right) &&
        !ImGui::IsMouseDown(ImGuiMouseButton_Middle)) {
      cameraDragging_ = false;
    } else {
      const ImVec2 d = io.MouseDelta;
      if (ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
        cam.azimuth -= d.x * 0.4;
        cam.elevation = std::clamp(cam.elevation + d.y * 0.4, -90.0, 90.0);
      } else if (ImGui::IsMouseDown(ImGuiMouseButton_Right)) {
        cam.zoom = std::clamp(cam.zoom * std::exp(-d.y * 0.01), 0.05, 50.0);
      } else if (ImGui::IsMouseDown(ImGuiMouseButton_Middle)) {
        cam.pan.x -= d.x / viewH_ / cam.zoom;
        cam.pan.y += d.y / viewH_ / cam.zoom;
      }
    }
  }
  if (!io.WantCaptureKeyboard) {
    auto pressed = [](int key) { return ImGui::IsKeyPressed(key, false); };
    if (pressed(GLFW_KEY_R)) {
      cam = Camera{};
    }
    struct AxisView {
      int key;
      double az, el;
    };
    const AxisView views[] = {{GLFW_KEY_1, 90, 0},  {GLFW_KEY_2, -90, 0}, {GLFW_KEY_3, 0, 90},
                              {GLFW_KEY_4, 0, -90}, {GLFW_KEY_5, 0, 0},   {GLFW_KEY_6, 180, 0}};
    for (const auto& v : views) {
      if (pressed(v.key)) {
        cam.azimuth = v.az;
        cam.elevation = v.el;
        cam.pan = {0.0, 0.0};
      }
    }
  }
  if (io.KeyCtrl && ImGui::IsKeyPressed(GLFW_KEY_O, false)) {
    openVolumeDialog();
  }
  if (io.KeyCtrl && ImGui::IsKeyPressed(GLFW_KEY_S, false)) {
    openSavePresetDialog();
  }
  if (ImGui::IsKeyPressed(GLFW_KEY_F12, false)) {
    wantScreenshot_ = true;
  }
}

void App::renderView() {
  int fbw = 0;
  int fbh = 0;
  glfwGetFramebufferSize(window_, &fbw, &fbh);
  const ImGuiIO& io = ImGui::GetIO();
  const float sx = io.DisplaySize.x > 0 ? static_cast<float>(fbw) / io.DisplaySize.x : 1.0f;
  const float sy = io.DisplaySize.y > 0 ? static_cast<float>(fbh) / io.DisplaySize.y : 1.0f;
  // The view: right of the settings panel, above the editor, below the menu bar (GL: bottom-left
  // origin).
  const int vx = static_cast<int>(viewX_ * sx);
  const int vw = std::max(1, static_cast<int>(viewW_ * sx));
  const int vh = std::max(1, static_cast<int>(viewH_ * sy));
  const int vy = fbh - static_cast<int>((viewY_ + viewH_) * sy);

  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, fbw, fbh);
  glDisable(GL_SCISSOR_TEST);
  glClearColor(static_cast<float>(p_.settings.background.r),
               static_cast<float>(p_.settings.background.g),
               static_cast<float>(p_.settings.background.b), 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  if (!volume_) {
    return;
  }

  const bool changed =
      forceInvalidate_ || tf_.version() != lastTfVersion_ || !(p_.settings == lastSettings_) ||
      !(p_.camera == lastCamera_) || vw != lastViewW_ || vh != lastViewH_ ||
      p_.compare.enabled != lastCompare_.enabled || p_.compare.what != lastCompare_.what ||
      p_.compare.heatmap != lastCompare_.heatmap;
  if (changed) {
    viewA_.invalidate();
    viewB_.invalidate();
    fullFrames_ = 0;
    p_.compare.statsValid = false;
  }
  forceInvalidate_ = false;
  lastTfVersion_ = tf_.version();
  lastSettings_ = p_.settings;
  lastCamera_ = p_.camera;
  lastViewW_ = vw;
  lastViewH_ = vh;
  lastCompare_ = p_.compare;

  // Still changing (a drag in progress or an edit this frame): stay at the preview.
  const bool interacting =
      changed && (cameraDragging_ || editor_.dragging || ImGui::IsAnyItemActive());
  const bool compare = p_.compare.enabled;
  const double budget = compare ? kFrameBudgetMs / 2.0 : kFrameBudgetMs;
  const bool aWasComplete = viewA_.status().complete;
  const bool bWasComplete = viewB_.status().complete;
  viewA_.update(caster_, tf_, p_.settings, p_.camera, vw, vh, interacting, budget);
  if (compare) {
    viewB_.update(caster_, tf_, ui::compareSettings(p_.settings, p_.compare.what), p_.camera, vw,
                  vh, interacting, budget);
  }

  if (compare) {
    const bool bothDone = viewA_.status().complete && viewB_.status().complete;
    const bool justDone = bothDone && (!aWasComplete || !bWasComplete);
    const bool previewing = !viewA_.status().complete && viewA_.status().rowsDone == 0 &&
                            !viewB_.status().complete && viewB_.status().rowsDone == 0;
    if (justDone || (changed && previewing) || (bothDone && !p_.compare.statsValid)) {
      std::vector<float> a;
      std::vector<float> b;
      int w = vw;
      int h = vh;
      if (bothDone) {
        a = viewA_.readFull();
        b = viewB_.readFull();
      } else {
        int bw = 0;
        int bh = 0;
        a = viewA_.readPreview(w, h);
        b = viewB_.readPreview(bw, bh);
      }
      std::vector<float> heat;
      p_.compare.stats =
          diffImages(a, b, p_.compare.heatScale, p_.compare.heatmap ? &heat : nullptr);
      p_.compare.statsValid = true;
      p_.compare.statsFromPreview = !bothDone;
      if (p_.compare.heatmap) {
        if (!heat_ || heat_->width() != w || heat_->height() != h) {
          heat_.emplace(w, h);
        }
        heat_->upload(heat);
      }
    }
    if (p_.compare.heatmap && heat_) {
      glBindFramebuffer(GL_READ_FRAMEBUFFER, heat_->framebuffer());
      glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
      glBlitFramebuffer(0, 0, heat_->width(), heat_->height(), vx, vy, vx + vw, vy + vh,
                        GL_COLOR_BUFFER_BIT, GL_NEAREST);
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
    } else {
      const double split = std::clamp(static_cast<double>(p_.compare.split), 0.01, 0.99);
      const int sxPix = static_cast<int>(std::lround(split * vw));
      viewA_.present(0, vx, vy, sxPix, vh, 0.0, split);
      viewB_.present(0, vx + sxPix, vy, vw - sxPix, vh, split, 1.0);
    }
  } else {
    viewA_.present(0, vx, vy, vw, vh);
  }
  const bool done = viewA_.status().complete && (!compare || viewB_.status().complete);
  if (done) {
    ++fullFrames_;
  }
}

void App::saveScreenshot(const std::string& path) {
  int fbw = 0;
  int fbh = 0;
  glfwGetFramebufferSize(window_, &fbw, &fbh);
  std::vector<float> pixels(static_cast<std::size_t>(fbw) * static_cast<std::size_t>(fbh) * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, fbw, fbh, GL_RGBA, GL_FLOAT, pixels.data());
  for (std::size_t i = 3; i < pixels.size(); i += 4) {
    pixels[i] = 1.0f;
  }
  writeImage(path, fbw, fbh, pixels);
}

int App::run() {
  ImGuiIO& io = ImGui::GetIO();
  auto lastFrame = std::chrono::steady_clock::now();
  while (!glfwWindowShouldClose(window_)) {
    const bool idle = !loading_ && viewA_.status().complete &&
                      (!p_.compare.enabled || viewB_.status().complete) &&
                      options_.screenshot.empty();
    if (idle) {
      glfwWaitEventsTimeout(0.25);  // nothing to refine: do not spin
    } else {
      glfwPollEvents();
    }
    if (!pendingDrop_.empty()) {
      startLoad(pendingDrop_);
      pendingDrop_.clear();
    }
    pollLoad();

    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    drawMenu();
    drawLeftPanel();
    drawEditorPanel();
    drawStatusBar();
    drawPopups();
    viewX_ = p_.leftPanelWidth;
    viewY_ = ImGui::GetFrameHeight();
    viewW_ = std::max(1.0f, io.DisplaySize.x - viewX_);
    viewH_ = std::max(1.0f, io.DisplaySize.y - viewY_ - p_.editorHeight - ImGui::GetFrameHeight());
    handleViewInput();
    if (p_.compare.enabled && !p_.compare.heatmap) {
      const float x = viewX_ + p_.compare.split * viewW_;
      ImGui::GetBackgroundDrawList()->AddLine(ImVec2(x, viewY_), ImVec2(x, viewY_ + viewH_),
                                              IM_COL32(255, 255, 255, 160));
      ImGui::GetBackgroundDrawList()->AddText(ImVec2(viewX_ + 8, viewY_ + 6),
                                              IM_COL32(255, 255, 255, 200),
                                              ui::compareLabel(p_.compare.what));
    }
    ImGui::Render();

    renderView();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

    if (!options_.screenshot.empty() && fullFrames_ >= options_.frames && !loading_) {
      try {
        saveScreenshot(options_.screenshot);
        std::cout << "wrote " << options_.screenshot << "\n";
        std::cout << "layout: view " << viewX_ << " " << viewY_ << " " << viewW_ << " " << viewH_
                  << " editor " << p_.leftPanelWidth << " "
                  << io.DisplaySize.y - ImGui::GetFrameHeight() - p_.editorHeight << " "
                  << io.DisplaySize.x - p_.leftPanelWidth << " " << p_.editorHeight << "\n";
      } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
        exitCode_ = 1;
      }
      glfwSetWindowShouldClose(window_, GLFW_TRUE);
    }
    if (wantScreenshot_) {
      wantScreenshot_ = false;
      char name[64];
      const std::time_t now = std::time(nullptr);
      std::strftime(name, sizeof name, "tfstudio-%Y%m%d-%H%M%S.png", std::localtime(&now));
      try {
        saveScreenshot(name);
        message_ = std::string("saved ") + name;
      } catch (const std::exception& e) {
        message_ = e.what();
      }
      messageUntil_ = glfwGetTime() + 4.0;
    }
    glfwSwapBuffers(window_);
    const auto now = std::chrono::steady_clock::now();
    frameMs_ = std::chrono::duration<double, std::milli>(now - lastFrame).count();
    lastFrame = now;
    if (frameLog_) {
      const ProgressiveStatus& st = viewA_.status();
      std::fprintf(frameLog_.get(), "%.2f %.2f %s %s %s %dx%d/%d\n", frameMs_, st.lastPassMs,
                   editor_.dragging ? "tf-drag" : "-", cameraDragging_ ? "orbit" : "-",
                   st.complete ? "full" : (st.rowsDone > 0 ? "refine" : "preview"), st.width,
                   st.height, st.previewDivisor);
      std::fflush(frameLog_.get());
    }
  }
  if (loading_) {
    loading_->control->cancel = true;
  }
  if (options_.screenshot.empty()) {
    glfwGetWindowPos(window_, &p_.windowX, &p_.windowY);
    glfwGetWindowSize(window_, &p_.windowWidth, &p_.windowHeight);
    std::string err;
    if (!savePersisted(p_, err)) {
      std::cerr << "warning: settings not saved: " << err << "\n";
    }
  }
  return exitCode_;
}

void dropCallback(GLFWwindow* window, int count, const char** paths) {
  auto* app = static_cast<App*>(glfwGetWindowUserPointer(window));
  if (app != nullptr && count > 0) {
    app->onDrop(paths[0]);
  }
}

}  // namespace

int runGui(const GuiOptions& options) {
  glfwSetErrorCallback([](int code, const char* text) {
    std::cerr << "GLFW error " << code << ": " << text << "\n";
  });
  if (!glfwInit()) {
    std::cerr << "error: no display for the GUI (is DISPLAY set?). Render headless instead:\n"
                 "  tfstudio render VOLUME -o image.png [--tf PRESET]\n"
                 "or run the GUI under a virtual display: xvfb-run -a -s \"-screen 0 1280x800x24\" "
                 "tfstudio\n";
    return 3;
  }
  std::string warning;
  Persisted persisted = options.screenshot.empty() ? loadPersisted(warning) : Persisted{};
  if (!warning.empty()) {
    std::cerr << "warning: " << warning << "\n";
  }
  if (!options.compare.empty()) {
    const char* names[] = {"compositing",       "association", "opacity-correction",
                           "early-termination", "filtering",   "step"};
    for (int i = 0; i < ui::kCompareCount; ++i) {
      if (options.compare == names[i]) {
        persisted.compare.enabled = true;
        persisted.compare.what = static_cast<ui::CompareWhat>(i);
        persisted.compare.heatmap = options.heatmap;
      }
    }
  }
  if (options.width > 0 && options.height > 0) {
    persisted.windowWidth = options.width;
    persisted.windowHeight = options.height;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  GLFWwindow* window = glfwCreateWindow(persisted.windowWidth, persisted.windowHeight, "TF Studio",
                                        nullptr, nullptr);
  if (window == nullptr) {
    std::cerr
        << "error: no usable OpenGL 4.5 core context for a window (GLFW could not create one)\n";
    glfwTerminate();
    return 3;
  }
  if (persisted.windowX >= 0 && persisted.windowY >= 0) {
    glfwSetWindowPos(window, persisted.windowX, persisted.windowY);
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(options.screenshot.empty() ? 1 : 0);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  std::error_code ec;
  fs::create_directories(configDir(), ec);
  static std::string iniPath = (configDir() / "imgui.ini").string();
  io.IniFilename = options.screenshot.empty() ? iniPath.c_str() : nullptr;
  ImGui::StyleColorsDark();
  ImGui::GetStyle().WindowRounding = 0.0f;
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 450 core");

  int code = 0;
  try {
    const GlInfo info = queryGlInfo();
    App app(window, options, persisted, info.renderer);
    glfwSetWindowUserPointer(window, &app);
    glfwSetDropCallback(window, dropCallback);
    std::string volume = options.volume;
    if (volume.empty()) {
      volume = !persisted.lastVolume.empty() && fs::exists(persisted.lastVolume)
                   ? persisted.lastVolume
                   : kDefaultVolume;
    }
    app.initialLoad(volume, options.tf);
    code = app.run();
    glfwSetWindowUserPointer(window, nullptr);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    code = 1;
  }
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  glfwTerminate();
  return code;
}

}  // namespace tfs::app
