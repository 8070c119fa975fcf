// The session end to end: what a relaunch brings back (the working TF, a preset file loaded into
// the browser), what a killed session leaves to restore (its scene and keyframes), and that
// SIGTERM is a normal close. Each test runs the real app under Xvfb with a config folder of its
// own.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "gui_test_support.h"

namespace fs = std::filesystem;

namespace {
using tfs::test::runCommand;
using tfs::test::timeoutFactor;
}  // namespace
// On relaunch the last volume comes back with its working TF and camera, not the default ramp.
TEST(Gui, TheWorkingTfComesBackOnRelaunch) {
  const fs::path out = fs::path(TFS_TEST_OUTPUT_DIR) / "gui" / "relaunch";
  fs::remove_all(out);
  fs::create_directories(out);
  {
    std::ofstream nrrd(out / "ramp.nrrd", std::ios::binary);
    nrrd << "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 16 16 16\nencoding: raw\n\n";
    for (int i = 0; i < 16 * 16 * 16; ++i) {
      nrrd.put(static_cast<char>(i % 256));
    }
  }
  const std::string env = "XDG_CONFIG_HOME='" + (out / "config").string() +
                          "' bash '" TFS_SOURCE_DIR "/tests/gui/with_xvfb.sh' '" TFS_APP "' ";
  int rc = 0;
  std::string log = runCommand(env + "'" + (out / "ramp.nrrd").string() +
                                   "' --tf '" TFS_SOURCE_DIR
                                   "/resources/presets/marschner-lobb-band.json' --screenshot '" +
                                   (out / "a.png").string() + "' --frames 1 --remember 2>&1",
                               rc);
  ASSERT_EQ(rc, 0) << log;
  // The second launch names nothing: the last volume, with its TF.
  log = runCommand(env + "--screenshot '" + (out / "b.png").string() + "' --save-scene '" +
                       (out / "b.scene.json").string() + "' --frames 1 --remember 2>&1",
                   rc);
  ASSERT_EQ(rc, 0) << log;
  std::ifstream in(out / "b.scene.json");
  const std::string scene((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(scene.find("ramp.nrrd"), std::string::npos) << scene.substr(0, 400);
  EXPECT_NE(scene.find("Marschner"), std::string::npos) << "the band preset, not the default ramp";
}

// A file of many presets loaded into the browser is listed again at the next start (it is
// re-imported, and stays in the list the session saves).
TEST(Gui, APresetFileLoadedIntoTheBrowserComesBackOnRelaunch) {
  const fs::path out = fs::path(TFS_TEST_OUTPUT_DIR) / "gui" / "imported";
  fs::remove_all(out);
  fs::create_directories(out);
  std::ofstream(out / "presets.xml")
      << "<?xml version=\"1.0\"?>\n<MRML>\n"
         "<VolumeProperty name=\"CT-One\" scalarOpacity=\"4 -1024 0 3071 1\" "
         "colorTransfer=\"8 -1024 0 0 0 3071 1 1 1\" shade=\"0\"/>\n"
         "<VolumeProperty name=\"CT-Two\" scalarOpacity=\"4 -1024 0 3071 0.5\" "
         "colorTransfer=\"8 -1024 1 0 0 3071 1 1 0\" shade=\"0\"/>\n</MRML>\n";
  const std::string env = "XDG_CONFIG_HOME='" + (out / "config").string() +
                          "' bash '" TFS_SOURCE_DIR "/tests/gui/with_xvfb.sh' '" TFS_APP "' ";
  int rc = 0;
  std::string log =
      runCommand(env + "synthetic:sphere:16 --tf '" + (out / "presets.xml").string() +
                     "' --screenshot '" + (out / "a.png").string() + "' --frames 1 --remember 2>&1",
                 rc);
  ASSERT_EQ(rc, 0) << log;
  const auto settingsText = [&] {
    std::ifstream in(out / "config" / "tfstudio" / "settings.json");
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  EXPECT_NE(settingsText().find("presets.xml"), std::string::npos) << "listed at the first exit";
  log = runCommand(env + "--panel presets --screenshot '" + (out / "b.png").string() +
                       "' --frames 1 --remember 2>&1",
                   rc);
  ASSERT_EQ(rc, 0) << log;
  EXPECT_EQ(log.find("no longer listed"), std::string::npos) << log;
  const std::string settings = settingsText();
  EXPECT_NE(settings.find("importedPresets"), std::string::npos) << settings.substr(0, 600);
  EXPECT_NE(settings.find("presets.xml"), std::string::npos) << "still listed after the relaunch";
}

namespace {
/// Waits until process `pid` has gone (a kill is delivered at once, the exit a moment later).
void waitGone(const std::string& pid) {
  for (int i = 0; i < 600 * timeoutFactor() && fs::exists("/proc/" + pid); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

/// The process id of the running app's autosave (session-PID.scene.json in `autosaves`), once it
/// has written one; empty after 120 s without.
std::string waitForAutosave(const fs::path& autosaves) {
  for (int i = 0; i < 240 * timeoutFactor(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(autosaves, ec)) {
      const std::string name = e.path().filename().string();
      if (name.rfind("session-", 0) == 0 && e.path().extension() == ".json") {
        return name.substr(8, name.find('.') - 8);
      }
    }
  }
  return {};
}

/// The scene autosave of process `pid` in `autosaves`.
fs::path autosavePathOf(const fs::path& autosaves, const std::string& pid) {
  return autosaves / ("session-" + pid + ".scene.json");
}

/// A test's own folder under the test output (emptied), the config folder the app is given in
/// it, that config's autosaves, and the command that starts the app so (on an Xvfb display of its
/// own, with_xvfb.sh).
struct AppSession {
  fs::path out;
  fs::path config;
  fs::path autosaves;
  std::string app;
};
AppSession freshSession(const std::string& name) {
  AppSession s;
  s.out = fs::path(TFS_TEST_OUTPUT_DIR) / "gui" / name;
  fs::remove_all(s.out);
  fs::create_directories(s.out);
  s.config = s.out / "config";
  s.autosaves = s.config / "tfstudio" / "autosave";
  s.app = "XDG_CONFIG_HOME='" + s.config.string() +
          "' bash '" TFS_SOURCE_DIR "/tests/gui/with_xvfb.sh' '" TFS_APP "' ";
  return s;
}

/// How many autosaves are left in `autosaves`.
int autosavesIn(const fs::path& autosaves) {
  std::error_code ec;
  int left = 0;
  for (const auto& e : fs::directory_iterator(autosaves, ec)) {
    left += e.path().extension() == ".json" ? 1 : 0;
  }
  return left;
}
}  // namespace

TEST(Gui, AKilledSessionIsOfferedAndRestoredAtTheNextStart) {
  const AppSession session = freshSession("crash");
  const fs::path& out = session.out;
  const fs::path& autosaves = session.autosaves;
  const std::string& env = session.app;
  // A normal run (no --screenshot) on a volume and a preset; killed once it has autosaved.
  int rc = 0;
  runCommand(env +
                 "synthetic:sphere:24 --size 640x400 --tf '" TFS_SOURCE_DIR
                 "/resources/presets/marschner-lobb-band.json' > '" +
                 (out / "first.log").string() + "' 2>&1 &",
             rc);
  const std::string pid = waitForAutosave(autosaves);
  ASSERT_FALSE(pid.empty()) << "no autosave within 120 s";
  // SIGKILL: no handler runs, nothing is saved at exit; only the autosave is left.
  runCommand("kill -KILL " + pid, rc);
  ASSERT_EQ(rc, 0) << "tfstudio (pid " << pid << ") was not running";
  waitGone(pid);
  // The next start offers it (the popup; in screenshot mode it says so) ...
  std::string log = runCommand(
      env + "--screenshot '" + (out / "offered.png").string() + "' --frames 1 --size 640x400 2>&1",
      rc);
  ASSERT_EQ(rc, 0) << log;
  EXPECT_NE(log.find("ended without closing"), std::string::npos) << log;
  EXPECT_NE(log.find("offered for restore"), std::string::npos) << log;
  // ... and restores it: the volume, the preset, as they were.
  log = runCommand(env + "--restore --screenshot '" + (out / "restored.png").string() +
                       "' --save-scene '" + (out / "restored.scene.json").string() +
                       "' --frames 1 --size 640x400 2>&1",
                   rc);
  ASSERT_EQ(rc, 0) << log;
  std::ifstream in(out / "restored.scene.json");
  const std::string scene((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(scene.find("synthetic:sphere:24"), std::string::npos) << scene.substr(0, 400);
  EXPECT_NE(scene.find("Marschner"), std::string::npos) << "the band preset, not the default";
  // Restored: the crashed session's file is gone, and nothing is offered again.
  const int left = autosavesIn(autosaves);
  EXPECT_EQ(left, 0);
}

// The keyframes are part of the work a crash must not lose: autosaved beside the scene while
// there are some, restored with it.
TEST(Gui, AKilledSessionsKeyframesAreRestoredWithIt) {
  const AppSession session = freshSession("crash-keyframes");
  const fs::path& out = session.out;
  const fs::path& autosaves = session.autosaves;
  const std::string& env = session.app;
  {
    std::ofstream a(out / "anim.json");
    a << R"({"format": "tfstudio.animation", "version": 1, "fps": 10, "size": [48, 32],
      "keyframes": [
        {"time": 0, "scene": {"format": "tfstudio.scene", "version": 1,
          "volume": {"path": "synthetic:sphere:12"}, "camera": {"azimuth": 350, "zoom": 1}}},
        {"time": 1.5, "scene": {"format": "tfstudio.scene", "version": 1,
          "volume": {"path": "synthetic:sphere:12"}, "camera": {"azimuth": 20, "zoom": 2}}}]})";
  }
  int rc = 0;
  runCommand(env + "--animation '" + (out / "anim.json").string() + "' --size 640x400 > '" +
                 (out / "first.log").string() + "' 2>&1 &",
             rc);
  const std::string pid = waitForAutosave(autosaves);
  ASSERT_FALSE(pid.empty()) << "no autosave within 120 s";
  const fs::path keyframes = autosaves / ("session-" + pid + ".animation.json");
  for (int i = 0; i < 240 * timeoutFactor() &&
                  !(fs::exists(keyframes) && fs::exists(autosavePathOf(autosaves, pid)));
       ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
  ASSERT_TRUE(fs::exists(keyframes)) << "the keyframes were not autosaved";
  runCommand("kill -KILL " + pid, rc);
  ASSERT_EQ(rc, 0) << "tfstudio (pid " << pid << ") was not running";
  waitGone(pid);
  const fs::path saved = out / "restored.animation.json";
  const std::string log =
      runCommand(env + "--restore --screenshot '" + (out / "restored.png").string() +
                     "' --save-animation '" + saved.string() + "' --frames 1 --size 640x400 2>&1",
                 rc);
  ASSERT_EQ(rc, 0) << log;
  std::ifstream in(saved);
  ASSERT_TRUE(in.good()) << "no keyframes to save after the restore: " << log;
  const nlohmann::json doc = nlohmann::json::parse(in);
  ASSERT_EQ(doc.at("keyframes").size(), 2u) << doc.dump(1);
  EXPECT_EQ(doc.at("keyframes")[1].at("time").get<double>(), 1.5);
  EXPECT_EQ(doc.at("keyframes")[1].at("scene").at("camera").at("azimuth").get<double>(), 20.0);
  EXPECT_EQ(doc.at("size"), nlohmann::json::array({48, 32}));
  EXPECT_EQ(autosavesIn(autosaves), 0) << "both autosaves are taken over by the restore";
}

// SIGTERM (a logout, a `kill`) is a normal close: the settings are saved, the autosave goes, the
// next start offers nothing; and a synthetic volume comes back like a file.
TEST(Gui, ATerminatedSessionIsANormalCloseAndASyntheticVolumeComesBack) {
  const AppSession session = freshSession("sigterm");
  const fs::path& out = session.out;
  const fs::path& autosaves = session.autosaves;
  const std::string& env = session.app;
  int rc = 0;
  runCommand(
      env + "synthetic:sphere:20 --size 640x400 > '" + (out / "first.log").string() + "' 2>&1 &",
      rc);
  const std::string pid = waitForAutosave(autosaves);
  ASSERT_FALSE(pid.empty()) << "no autosave within 120 s";
  runCommand("kill -TERM " + pid, rc);
  ASSERT_EQ(rc, 0) << "tfstudio (pid " << pid << ") was not running";
  for (int i = 0; i < 120 * timeoutFactor() && fs::exists("/proc/" + pid); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
  }
  ASSERT_FALSE(fs::exists("/proc/" + pid)) << "SIGTERM did not close the app";
  const int left = autosavesIn(autosaves);
  EXPECT_EQ(left, 0) << "a normal close removes its autosave";
  const std::string log = runCommand(env + "--screenshot '" + (out / "next.png").string() +
                                         "' --save-scene '" + (out / "next.scene.json").string() +
                                         "' --frames 1 --size 640x400 --remember 2>&1",
                                     rc);
  ASSERT_EQ(rc, 0) << log;
  EXPECT_EQ(log.find("ended without closing"), std::string::npos) << log;
  std::ifstream in(out / "next.scene.json");
  const std::string scene((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(scene.find("synthetic:sphere:20"), std::string::npos)
      << "the synthetic volume of the last session: " << scene.substr(0, 400);
}

namespace {
std::string readAll(const fs::path& file) {
  std::ifstream in(file);
  return {(std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()};
}
}  // namespace

// A relaunch brings back the label map (its table as edited and its mode) and the keyframes with
// the last volume, as Slicer restores a scene; a label map that has gone since is left out and
// the rest still comes back.
TEST(Gui, TheLabelMapAndTheKeyframesComeBackOnRelaunch) {
  const AppSession session = freshSession("relaunch-labels");
  const fs::path& out = session.out;
  {
    std::ofstream seg(out / "seg.nrrd", std::ios::binary);
    seg << "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 12 12 12\nencoding: raw\n\n";
    for (int i = 0; i < 12 * 12 * 12; ++i) {
      seg.put(static_cast<char>(i < 6 * 12 * 12 ? 1 : 2));
    }
    std::ofstream a(out / "anim.json");
    a << R"({"format": "tfstudio.animation", "version": 1, "fps": 10, "size": [48, 32],
      "keyframes": [
        {"time": 0, "scene": {"format": "tfstudio.scene", "version": 1,
          "volume": {"path": "synthetic:sphere:12"}, "camera": {"azimuth": 350}}},
        {"time": 2.5, "scene": {"format": "tfstudio.scene", "version": 1,
          "volume": {"path": "synthetic:sphere:12"}, "camera": {"azimuth": 40}}}]})";
  }
  int rc = 0;
  std::string log =
      runCommand(session.app + "--animation '" + (out / "anim.json").string() + "' --labels '" +
                     (out / "seg.nrrd").string() + "' --screenshot '" + (out / "a.png").string() +
                     "' --frames 1 --remember 2>&1",
                 rc);
  ASSERT_EQ(rc, 0) << log;
  // The next launch names nothing.
  const std::string next = "--screenshot '" + (out / "b.png").string() + "' --save-scene '" +
                           (out / "b.scene.json").string() + "' --save-animation '" +
                           (out / "b.animation.json").string() + "' --frames 1 --remember 2>&1";
  log = runCommand(session.app + next, rc);
  ASSERT_EQ(rc, 0) << log;
  const nlohmann::json scene = nlohmann::json::parse(readAll(out / "b.scene.json"));
  ASSERT_TRUE(scene.at("volume").contains("labels")) << scene.dump(1).substr(0, 600);
  EXPECT_NE(scene["volume"]["labels"].at("path").get<std::string>().find("seg.nrrd"),
            std::string::npos);
  EXPECT_EQ(scene["volume"]["labels"].at("table").at("labels").size(), 2u)
      << "the table as it was: ids 1 and 2";
  const nlohmann::json anim = nlohmann::json::parse(readAll(out / "b.animation.json"));
  ASSERT_EQ(anim.at("keyframes").size(), 2u) << anim.dump(1).substr(0, 600);
  EXPECT_EQ(anim["keyframes"][1].at("time").get<double>(), 2.5);
  EXPECT_EQ(anim.at("size"), nlohmann::json::array({48, 32}));

  // The map has gone: the volume and the keyframes still come back.
  fs::remove(out / "seg.nrrd");
  fs::remove(out / "b.scene.json");
  fs::remove(out / "b.animation.json");
  log = runCommand(session.app + next, rc);
  ASSERT_EQ(rc, 0) << "a label map that has gone is not fatal: " << log;
  const nlohmann::json again = nlohmann::json::parse(readAll(out / "b.scene.json"));
  EXPECT_EQ(again.at("volume").at("path"), "synthetic:sphere:12");
  EXPECT_FALSE(again["volume"].contains("labels"));
  EXPECT_EQ(nlohmann::json::parse(readAll(out / "b.animation.json")).at("keyframes").size(), 2u);
}

// A spacing given for a volume (--spacing, the info panel's Set) is remembered for that file: the
// next launch opens it so again, and the scenes it saves carry it (as the CLI renders them).
TEST(Gui, AGivenSpacingIsRememberedForItsFile) {
  const AppSession session = freshSession("spacing");
  const fs::path& out = session.out;
  int rc = 0;
  const std::string save = " --screenshot '" + (out / "a.png").string() + "' --save-scene '" +
                           (out / "a.scene.json").string() + "' --frames 1 --remember 2>&1";
  std::string log = runCommand(session.app + "synthetic:sphere:12 --spacing 0.5,0.5,2" + save, rc);
  ASSERT_EQ(rc, 0) << log;
  auto spacingOf = [&](const fs::path& scene) {
    return nlohmann::json::parse(readAll(scene)).at("volume").value("spacing", nlohmann::json());
  };
  EXPECT_EQ(spacingOf(out / "a.scene.json"), nlohmann::json::array({0.5, 0.5, 2.0}));
  fs::remove(out / "a.scene.json");
  log = runCommand(session.app + "synthetic:sphere:12" + save, rc);
  ASSERT_EQ(rc, 0) << log;
  EXPECT_EQ(spacingOf(out / "a.scene.json"), nlohmann::json::array({0.5, 0.5, 2.0}))
      << "remembered for synthetic:sphere:12";
  fs::remove(out / "a.scene.json");
  log = runCommand(session.app + "synthetic:sphere:10" + save, rc);
  ASSERT_EQ(rc, 0) << log;
  EXPECT_TRUE(spacingOf(out / "a.scene.json").is_null()) << "another file keeps its own";
  EXPECT_EQ(log.find("--spacing"), std::string::npos) << log;
}
