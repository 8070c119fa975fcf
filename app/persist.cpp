// GUI state persistence.
#include "app/persist.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "app/user_folders.h"
#include "renderer/core/error.h"
#include "renderer/core/files.h"
#include "renderer/core/text_util.h"
#include "renderer/formats/scene/scene_io.h"
#include "renderer/formats/tf/preset_io.h"
#include "renderer/formats/tf/preset_library.h"

namespace tfs::app {
using nlohmann::json;

namespace {
template <typename T>
void get(const json& j, const char* key, T& out) {
  auto it = j.find(key);
  if (it == j.end()) {
    return;
  }
  try {
    out = it->get<T>();
  } catch (const json::exception&) {
    // keep the default
  }
}

constexpr const char* kSettingsFile = "settings.json";

}  // namespace

namespace {

json spacingsToJson(const std::vector<std::pair<std::string, std::array<double, 3>>>& list) {
  json out = json::object();
  for (const auto& [path, sp] : list) {
    out[detail::jsonSafe(path)] = {sp[0], sp[1], sp[2]};
  }
  return out;
}

/// Each entry that is three positive finite numbers (a hand-edited file never stops the app).
void readSpacings(const json& in, Persisted& p) {
  for (const auto& [key, value] : in.items()) {
    if (!value.is_array() || value.size() != 3 || p.spacings.size() >= kMaxRememberedSpacings) {
      continue;
    }
    std::array<double, 3> sp{};
    bool ok = true;
    for (std::size_t a = 0; a < 3; ++a) {
      ok = ok && value[a].is_number();
      sp[a] = ok ? value[a].get<double>() : 0.0;
      ok = ok && std::isfinite(sp[a]) && sp[a] >= 1e-9 && sp[a] <= 1e9;
    }
    if (ok) {
      p.spacings.emplace_back(detail::fromJsonSafe(key), sp);
    }
  }
}

}  // namespace

std::optional<std::array<double, 3>> rememberedSpacing(const Persisted& p,
                                                       const std::string& path) {
  for (const auto& [file, sp] : p.spacings) {
    if (file == path) {
      return sp;
    }
  }
  return std::nullopt;
}

void rememberSpacing(Persisted& p, const std::string& path,
                     const std::optional<std::array<double, 3>>& spacing) {
  std::erase_if(p.spacings, [&](const auto& e) { return e.first == path; });
  if (spacing) {
    p.spacings.insert(p.spacings.begin(), {path, *spacing});
    if (p.spacings.size() > kMaxRememberedSpacings) {
      p.spacings.resize(kMaxRememberedSpacings);
    }
  }
}

json toJson(const Persisted& p) {
  // File names are bytes; jsonSafe carries those that are not UTF-8 (text_util.h).
  auto safeList = [](const std::vector<std::string>& list) {
    json out = json::array();
    for (const std::string& e : list) {
      out.push_back(detail::jsonSafe(e));
    }
    return out;
  };
  json folders = json::object();
  for (const auto& [kind, folder] : p.folders) {
    folders[detail::jsonSafe(kind)] = detail::jsonSafe(folder);
  }
  // The same objects as a scene's "render" and "camera" (docs/contract.md §5).
  const json settings = renderSettingsToJson(p.settings);
  const json camera = cameraToJson(p.camera);
  json compare = {{"enabled", p.compare.enabled},
                  {"what", compareName(p.compare.what)},
                  {"heatmap", p.compare.heatmap},
                  {"split", p.compare.split},
                  {"heatScale", p.compare.heatScale}};
  return {
      {"window",
       {{"x", p.windowX}, {"y", p.windowY}, {"width", p.windowWidth}, {"height", p.windowHeight}}},
      {"panels",
       {{"left", p.leftPanelWidth},
        {"editor", p.editorHeight},
        {"layout", p.fourViews ? "four" : "3d"},
        {"sliceWindow", p.sliceWindow},
        {"labelFill", p.labelFill},
        {"labelOutline", p.labelOutline}}},
      {"settings", settings},
      {"camera", camera},
      {"compare", compare},
      {"lastVolume", detail::jsonSafe(p.lastVolume)},
      {"recentScenes", safeList(p.recentScenes)},
      {"recentVolumes", safeList(p.recentVolumes)},
      {"importedPresets", safeList(p.importedPresets)},
      {"folders", folders},
      {"spacings", spacingsToJson(p.spacings)},
      {"presetRange", p.presetRange},
      {"tf", p.tf},
      {"labels", p.labels},
      {"keyframes", p.keyframes}};
}

Persisted persistedFromJson(const json& j) {
  Persisted p;
  if (!j.is_object()) {
    return p;
  }
  if (auto w = j.find("window"); w != j.end() && w->is_object()) {
    get(*w, "x", p.windowX);
    get(*w, "y", p.windowY);
    get(*w, "width", p.windowWidth);
    get(*w, "height", p.windowHeight);
    p.windowWidth = std::clamp(p.windowWidth, 640, 8192);
    p.windowHeight = std::clamp(p.windowHeight, 480, 8192);
  }
  if (auto w = j.find("panels"); w != j.end() && w->is_object()) {
    get(*w, "left", p.leftPanelWidth);
    get(*w, "editor", p.editorHeight);
    if (auto l = w->find("layout"); l != w->end() && l->is_string()) {
      p.fourViews = l->get<std::string>() == "four";
    }
    get(*w, "sliceWindow", p.sliceWindow);
    get(*w, "labelFill", p.labelFill);
    get(*w, "labelOutline", p.labelOutline);
    p.labelFill = std::isfinite(p.labelFill) ? std::clamp(p.labelFill, 0.0, 1.0) : 0.5;
    p.leftPanelWidth = std::clamp(p.leftPanelWidth, 200.0f, 1200.0f);
    p.editorHeight = std::clamp(p.editorHeight, 150.0f, 1200.0f);
  }
  if (auto s = j.find("settings"); s != j.end() && s->is_object()) {
    // Read by the field table as a scene's "render" is; a value it refuses keeps its default.
    p.settings = renderSettingsFromJson(*s, kSettingsFile, RenderSettings{}, true);
  }
  if (auto c = j.find("camera"); c != j.end() && c->is_object()) {
    p.camera = cameraFromJson(*c, kSettingsFile, Camera{}, true);
  }
  if (auto c = j.find("compare"); c != j.end() && c->is_object()) {
    get(*c, "enabled", p.compare.enabled);
    // By name; files written before names were used hold the enum's index.
    if (auto w = c->find("what"); w != c->end() && w->is_string()) {
      p.compare.what = parseCompareName(w->get<std::string>()).value_or(p.compare.what);
    } else if (w != c->end() && w->is_number_integer()) {
      const int i = w->get<int>();
      const auto choices = compareChoices();
      if (i >= 0 && i < static_cast<int>(choices.size())) {
        p.compare.what = choices[static_cast<std::size_t>(i)].what;
      }
    }
    get(*c, "heatmap", p.compare.heatmap);
    get(*c, "split", p.compare.split);
    get(*c, "heatScale", p.compare.heatScale);
  }
  get(j, "lastVolume", p.lastVolume);
  p.lastVolume = detail::fromJsonSafe(p.lastVolume);
  if (auto t = j.find("tf"); t != j.end() && t->is_object()) {
    p.tf = *t;
  }
  get(j, "presetRange", p.presetRange);
  if (auto sp = j.find("spacings"); sp != j.end() && sp->is_object()) {
    readSpacings(*sp, p);
  }
  if (auto l = j.find("labels"); l != j.end() && l->is_object()) {
    p.labels = *l;
  }
  if (auto k = j.find("keyframes"); k != j.end() && k->is_object()) {
    p.keyframes = *k;
  }
  const std::pair<const char*, std::vector<std::string>*> lists[] = {
      {"recentScenes", &p.recentScenes},
      {"recentVolumes", &p.recentVolumes},
      {"importedPresets", &p.importedPresets}};
  for (const auto& [key, list] : lists) {
    if (auto r = j.find(key); r != j.end() && r->is_array()) {
      for (const auto& e : *r) {
        if (e.is_string() && list->size() < kMaxRecentScenes) {
          list->push_back(detail::fromJsonSafe(e.get<std::string>()));
        }
      }
    }
  }
  if (auto f = j.find("folders"); f != j.end() && f->is_object()) {
    for (auto it = f->begin(); it != f->end(); ++it) {
      if (it.value().is_string()) {
        p.folders[it.key()] = detail::fromJsonSafe(it.value().get<std::string>());
      }
    }
  }
  return p;
}

void fitWindowToWorkArea(int& width, int& height, int workW, int workH) {
  if (workW <= 0 || workH <= 0) {
    return;
  }
  width = std::min(width, workW);
  height = std::min(height, workH);
}

void rememberRecent(std::vector<std::string>& recent, const std::string& path) {
  recent.erase(std::remove(recent.begin(), recent.end(), path), recent.end());
  recent.insert(recent.begin(), path);
  if (recent.size() > kMaxRecentScenes) {
    recent.resize(kMaxRecentScenes);
  }
}

std::optional<json> readConfigJson(const std::filesystem::path& path, std::string& note) {
  std::error_code ec;
  if (!std::filesystem::exists(std::filesystem::symlink_status(path, ec))) {
    return std::nullopt;
  }
  try {
    // The volumes' guards: a regular file (a FIFO would block), at most kMaxConfigBytes.
    requireRegularFile(path.string(), "configuration");
    const auto size = std::filesystem::file_size(path, ec);
    if (ec || size > kMaxConfigBytes) {
      throw InputError(path.string() + ": larger than " + std::to_string(kMaxConfigBytes >> 20) +
                       " MiB, not a configuration file");
    }
    return loadJsonFile(path.string(), "configuration");
  } catch (const Error& e) {
    const std::filesystem::path aside = path.string() + ".bad";
    std::filesystem::rename(path, aside, ec);
    note = std::string(e.what()) +
           (ec ? "; ignored (it could not be moved aside: " + ec.message() + ")"
               : "; moved aside to " + aside.string() + ", the defaults are used");
    return std::nullopt;
  }
}

Persisted loadPersisted(std::string& warning) {
  const auto j = readConfigJson(configDir() / kSettingsFile, warning);
  Persisted p = j ? persistedFromJson(*j) : Persisted{};
  p.startupNote = warning;
  return p;
}

bool savePersisted(const Persisted& p, std::string& error) {
  try {
    std::filesystem::create_directories(configDir());
    writeFileAtomically((configDir() / kSettingsFile).string(), toJson(p).dump(2) + "\n");
    return true;
  } catch (const std::exception& e) {
    error = e.what();
    return false;
  }
}

}  // namespace tfs::app
