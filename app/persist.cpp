// GUI state persistence.
#include "app/persist.h"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "app/user_folders.h"
#include "renderer/core/error.h"
#include "renderer/formats/scene/scene_io.h"
#include "renderer/formats/tf/preset_io.h"
#include "renderer/tf/preset_library.h"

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

void getVec3(const json& j, const char* key, glm::dvec3& out) {
  auto it = j.find(key);
  if (it != j.end() && it->is_array() && it->size() == 3 && (*it)[0].is_number()) {
    out = {(*it)[0].get<double>(), (*it)[1].get<double>(), (*it)[2].get<double>()};
  }
}
}  // namespace

json toJson(const Persisted& p) {
  // The same objects as a scene's "render" and "camera" (DESIGN.md §5).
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
      {"panels", {{"left", p.leftPanelWidth}, {"editor", p.editorHeight}}},
      {"settings", settings},
      {"camera", camera},
      {"compare", compare},
      {"lastVolume", p.lastVolume},
      {"recentScenes", p.recentScenes},
      {"recentVolumes", p.recentVolumes},
      {"folders", p.folders},
      {"tf", p.tf}};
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
    p.leftPanelWidth = std::clamp(p.leftPanelWidth, 200.0f, 1200.0f);
    p.editorHeight = std::clamp(p.editorHeight, 150.0f, 1200.0f);
  }
  if (auto s = j.find("settings"); s != j.end() && s->is_object()) {
    RenderSettings& r = p.settings;
    std::string mode;
    get(*s, "mode", mode);
    r.mode = valueOf(kRenderModeNames, mode).value_or(r.mode);
    get(*s, "step", r.step);
    if (!(r.step >= 0.01 && r.step <= 16.0)) {
      r.step = RenderSettings{}.step;
    }
    std::string order;
    get(*s, "compositing", order);
    r.compositing = valueOf(kCompositingNames, order).value_or(r.compositing);
    std::string classification;
    get(*s, "classification", classification);
    r.classification = valueOf(kClassificationNames, classification).value_or(r.classification);
    get(*s, "earlyTermination", r.earlyTermination);
    get(*s, "ertThreshold", r.ertThreshold);
    r.ertThreshold = std::clamp(r.ertThreshold, 1e-3, 1.0);
    get(*s, "opacityCorrection", r.opacityCorrection);
    get(*s, "associated", r.associated);
    get(*s, "jitter", r.jitter);
    get(*s, "exactFiltering", r.exactFiltering);
    getVec3(*s, "background", r.background);
    if (auto sh = s->find("shading"); sh != s->end() && sh->is_object()) {
      get(*sh, "enabled", r.shading.enabled);
      get(*sh, "ambient", r.shading.ambient);
      get(*sh, "diffuse", r.shading.diffuse);
      get(*sh, "specular", r.shading.specular);
      get(*sh, "shininess", r.shading.shininess);
    }
  }
  if (auto c = j.find("camera"); c != j.end() && c->is_object()) {
    std::string proj;
    get(*c, "projection", proj);
    p.camera.projection = valueOf(kProjectionNames, proj).value_or(p.camera.projection);
    get(*c, "azimuth", p.camera.azimuth);
    get(*c, "elevation", p.camera.elevation);
    get(*c, "zoom", p.camera.zoom);
    get(*c, "roll", p.camera.roll);
    if (!(p.camera.zoom > 0.0)) {
      p.camera.zoom = Camera{}.zoom;
    }
    if (auto pan = c->find("pan");
        pan != c->end() && pan->is_array() && pan->size() == 2 && (*pan)[0].is_number()) {
      p.camera.pan = {(*pan)[0].get<double>(), (*pan)[1].get<double>()};
    }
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
  if (auto t = j.find("tf"); t != j.end() && t->is_object()) {
    p.tf = *t;
  }
  const std::pair<const char*, std::vector<std::string>*> lists[] = {
      {"recentScenes", &p.recentScenes}, {"recentVolumes", &p.recentVolumes}};
  for (const auto& [key, list] : lists) {
    if (auto r = j.find(key); r != j.end() && r->is_array()) {
      for (const auto& e : *r) {
        if (e.is_string() && list->size() < kMaxRecentScenes) {
          list->push_back(e.get<std::string>());
        }
      }
    }
  }
  if (auto f = j.find("folders"); f != j.end() && f->is_object()) {
    for (auto it = f->begin(); it != f->end(); ++it) {
      if (it.value().is_string()) {
        p.folders[it.key()] = it.value().get<std::string>();
      }
    }
  }
  return p;
}

void rememberRecent(std::vector<std::string>& recent, const std::string& path) {
  recent.erase(std::remove(recent.begin(), recent.end(), path), recent.end());
  recent.insert(recent.begin(), path);
  if (recent.size() > kMaxRecentScenes) {
    recent.resize(kMaxRecentScenes);
  }
}

Persisted loadPersisted(std::string& warning) {
  const auto path = configDir() / "settings.json";
  std::ifstream in(path);
  if (!in) {
    return Persisted{};
  }
  try {
    return persistedFromJson(json::parse(in));
  } catch (const json::exception& e) {
    warning = path.string() + ": ignored (" + e.what() + ")";
    return Persisted{};
  }
}

bool savePersisted(const Persisted& p, std::string& error) {
  try {
    std::filesystem::create_directories(configDir());
    writeFileAtomically((configDir() / "settings.json").string(), toJson(p).dump(2) + "\n");
    return true;
  } catch (const std::exception& e) {
    error = e.what();
    return false;
  }
}

}  // namespace tfs::app
