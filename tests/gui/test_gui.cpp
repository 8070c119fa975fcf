// End-to-end: the real app under Xvfb takes a screenshot of itself; the image must show the
// editor and a non-empty volume region.
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "gui_test_support.h"
#include "renderer/image/image_io.h"
#include "renderer/render/camera.h"
#include "renderer/render/empty_space.h"
#include "renderer/volume/synthetic.h"

namespace fs = std::filesystem;

namespace {
using tfs::test::runCommand;
using tfs::test::timeoutFactor;

struct Region {
  int x, y, w, h;  // top-left origin, pixels
};

/// Fraction of pixels in `r` that differ from `ref` by more than 0.1 in some channel, and the
/// number of distinct grey levels (a UI has text and widgets; an empty area has one).
void stats(const std::vector<float>& img, int width, int height, Region r, const float ref[3],
           double& differing, int& levels) {
  std::vector<bool> seen(256, false);
  long long n = 0;
  long long d = 0;
  for (int y = r.y; y < r.y + r.h; ++y) {
    for (int x = r.x; x < r.x + r.w; ++x) {
      const float* p = &img[(static_cast<std::size_t>(height - 1 - y) * width + x) * 4];
      bool diff = false;
      for (int c = 0; c < 3; ++c) {
        diff |= std::abs(p[c] - ref[c]) > 0.1f;
      }
      d += diff ? 1 : 0;
      ++n;
      seen[static_cast<std::size_t>(std::clamp(p[0] * 255.0f, 0.0f, 255.0f))] = true;
    }
  }
  differing = n > 0 ? static_cast<double>(d) / static_cast<double>(n) : 0.0;
  levels = static_cast<int>(std::count(seen.begin(), seen.end(), true));
}
}  // namespace

TEST(Gui, ScreenshotShowsTheEditorAndTheVolume) {
  const fs::path out = fs::path(TFS_TEST_OUTPUT_DIR) / "gui";
  fs::create_directories(out);
  const fs::path png = out / "screenshot.png";
  fs::remove(png);
  const std::string cmd = "XDG_CONFIG_HOME='" + (out / "config").string() +
                          "' bash '" TFS_SOURCE_DIR "/tests/gui/with_xvfb.sh' '" TFS_APP
                          "' synthetic:marschner-lobb --screenshot '" +
                          png.string() + "' --frames 5 2>&1";
  int rc = 0;
  const std::string log = runCommand(cmd, rc);
  ASSERT_EQ(rc, 0) << log;
  ASSERT_TRUE(fs::exists(png)) << log;
  // "layout: view X Y W H editor X Y W H"
  const auto pos = log.find("layout: view");
  ASSERT_NE(pos, std::string::npos) << log;
  std::istringstream in(log.substr(pos + 12));
  float v[4];
  float e[4];
  std::string word;
  in >> v[0] >> v[1] >> v[2] >> v[3] >> word >> e[0] >> e[1] >> e[2] >> e[3];
  ASSERT_EQ(word, "editor") << log;

  int w = 0;
  int h = 0;
  const auto img = tfs::readImage(png.string(), w, h);
  EXPECT_EQ(w, 1280);
  EXPECT_EQ(h, 800);
  const float black[3] = {0, 0, 0};
  double differing = 0.0;
  int levels = 0;
  stats(img, w, h,
        {static_cast<int>(v[0]), static_cast<int>(v[1]), static_cast<int>(v[2]),
         static_cast<int>(v[3])},
        black, differing, levels);
  std::printf("volume region: %.1f%% of pixels lit, %d levels\n", differing * 100.0, levels);
  EXPECT_GT(differing, 0.05) << "the volume region is (nearly) empty";
  stats(img, w, h,
        {static_cast<int>(e[0]), static_cast<int>(e[1]), static_cast<int>(e[2]),
         static_cast<int>(e[3])},
        black, differing, levels);
  std::printf("editor region: %.1f%% differ from black, %d levels\n", differing * 100.0, levels);
  EXPECT_GT(levels, 20) << "the editor region shows no widgets";
  EXPECT_GT(differing, 0.05);
}

TEST(Gui, BadVolumeInScreenshotModeExitsWithTwo) {
  int rc = 0;
  const std::string log =
      runCommand("bash '" TFS_SOURCE_DIR "/tests/gui/with_xvfb.sh' '" TFS_APP
                 "' /nonexistent.nrrd --screenshot /tmp/never.png --frames 1 2>&1",
                 rc);
  EXPECT_EQ(rc, 2) << log;
  EXPECT_NE(log.find("/nonexistent.nrrd: no such file"), std::string::npos) << log;
}

TEST(Gui, NoDisplaySaysHowToRenderHeadless) {
  int rc = 0;
  const std::string log =
      runCommand("env -u DISPLAY -u WAYLAND_DISPLAY '" TFS_APP "' synthetic:sphere 2>&1", rc);
  EXPECT_EQ(rc, 3) << log;
  EXPECT_NE(log.find("tfstudio render"), std::string::npos) << log;
}

// A frame that throws (here one the app is told to throw, as a shader that fails to build would)
// shows the error, and the app goes on: it still renders its full-quality frames, takes its
// screenshot and exits 0.
TEST(Gui, ExceptionInAFrameIsShownAndTheAppKeepsRunning) {
  // A folder of its own: ctest runs tests side by side, and two apps must not share a config.
  const fs::path out = fs::path(TFS_TEST_OUTPUT_DIR) / "gui" / "frame-error";
  fs::create_directories(out);
  const fs::path png = out / "after-frame-error.png";
  fs::remove(png);
  int rc = 0;
  const std::string log =
      runCommand("TFS_TEST_THROW_AT_FRAME=3 XDG_CONFIG_HOME='" + (out / "config").string() +
                     "' bash '" TFS_SOURCE_DIR "/tests/gui/with_xvfb.sh' '" TFS_APP
                     "' synthetic:marschner-lobb:32 --screenshot '" +
                     png.string() + "' --frames 3 2>&1",
                 rc);
  EXPECT_EQ(rc, 0) << log;
  EXPECT_NE(log.find("error (shown in the window): injected test failure"), std::string::npos)
      << log;
  EXPECT_TRUE(fs::exists(png)) << log;
}

// docs/contract.md §5: the view the GUI shows at full quality and the CLI's render of the scene
// saved from it are the same image. The GUI opens a scene (shading, jitter, an oblique camera),
// saves its view as a scene, and the CLI renders that; the view region of the screenshot must match
// within 1/255 per channel (the orientation marker's corner left out).
TEST(Gui, SceneSavedFromTheGuiRendersTheSameImageInTheCli) {
  const fs::path out = fs::path(TFS_TEST_OUTPUT_DIR) / "gui" / "scene";
  fs::remove_all(out);
  fs::create_directories(out);
  {
    std::ofstream in(out / "in.scene.json");
    in << R"({"format": "tfstudio.scene", "version": 1,
      "volume": {"path": "synthetic:marschner-lobb:40"},
      "transferFunction": {"space": "normalized", "referenceStep": 1,
        "color": [{"x": 0, "rgb": [0.2, 0.5, 1]}, {"x": 1, "rgb": [1, 0.8, 0.3]}],
        "opacity": [{"x": 0.3, "alpha": 0}, {"x": 0.6, "alpha": 0.6}, {"x": 0.9, "alpha": 0.1}]},
      "render": {"step": 0.8, "jitter": true, "background": [0.1, 0.12, 0.2],
                 "shading": {"enabled": true, "ambient": 0.25, "diffuse": 0.7, "specular": 0.4}},
      "camera": {"azimuth": -35, "elevation": 25, "zoom": 1.3, "pan": [0.05, 0]},
      "note": "kept"})";
  }
  const fs::path png = out / "gui.png";
  const fs::path saved = out / "saved.scene.json";
  int rc = 0;
  const std::string log =
      runCommand("XDG_CONFIG_HOME='" + (out / "config").string() +
                     "' bash '" TFS_SOURCE_DIR "/tests/gui/with_xvfb.sh' '" TFS_APP "' --scene '" +
                     (out / "in.scene.json").string() + "' --size 720x560 --screenshot '" +
                     png.string() + "' --save-scene '" + saved.string() + "' --frames 3 2>&1",
                 rc);
  ASSERT_EQ(rc, 0) << log;
  ASSERT_TRUE(fs::exists(saved)) << log;
  const std::string text = [&] {
    std::ifstream in(saved);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }();
  EXPECT_NE(text.find("\"note\": \"kept\""), std::string::npos) << "unknown keys survive";
  EXPECT_NE(text.find("\"azimuth\": -35"), std::string::npos) << text;
  const fs::path cli = out / "cli.exr";  // float: no 8-bit rounding or alpha games on read
  const std::string cliLog = runCommand(
      "'" TFS_APP "' render --scene '" + saved.string() + "' -o '" + cli.string() + "' 2>&1", rc);
  ASSERT_EQ(rc, 0) << cliLog;

  const auto pos = log.find("layout: view");
  ASSERT_NE(pos, std::string::npos) << log;
  std::istringstream in(log.substr(pos + 12));
  float v[4];
  in >> v[0] >> v[1] >> v[2] >> v[3];
  int gw = 0;
  int gh = 0;
  int cw = 0;
  int ch = 0;
  const std::vector<float> gui = tfs::readImage(png.string(), gw, gh);
  const std::vector<float> img = tfs::readImage(cli.string(), cw, ch);
  ASSERT_EQ(cw, static_cast<int>(v[2])) << "the scene holds the view's size";
  ASSERT_EQ(ch, static_cast<int>(v[3]));
  const int vx = static_cast<int>(v[0]);
  const int vy = static_cast<int>(v[1]);
  constexpr int kMarkerCorner = 96;  // the orientation marker sits in the bottom-right corner
  double worst = 0.0;
  long long compared = 0;
  long long lit = 0;
  for (int y = 0; y < ch; ++y) {  // top-left origin in the view
    for (int x = 0; x < cw; ++x) {
      if (x >= cw - kMarkerCorner && y >= ch - kMarkerCorner) {
        continue;
      }
      const float* c = &img[(static_cast<std::size_t>(ch - 1 - y) * cw + x) * 4];
      const float* g = &gui[(static_cast<std::size_t>(gh - 1 - (vy + y)) * gw + vx + x) * 4];
      for (int k = 0; k < 3; ++k) {
        worst = std::max(worst, static_cast<double>(std::abs(c[k] - g[k])));
      }
      lit += c[0] + c[1] + c[2] > 0.5f ? 1 : 0;
      ++compared;
    }
  }
  std::printf("max |GUI view - CLI render| = %.5f (%.2f/255) over %lld pixels\n", worst,
              worst * 255.0, compared);
  EXPECT_GT(compared, 10000);
  EXPECT_GT(lit, compared / 50) << "the volume is in view";
  EXPECT_LE(worst, 1.0 / 255.0 + 1e-6) << "GUI view vs CLI render of its scene";
}

// No text in the main windows is cut: each panel, the shortcuts window and the ray inspector, at
// 1280x800 and at 1024x640, on a CT-like volume (its axis runs from -1000 to 3000).
TEST(Gui, NoTextIsClippedInTheMainWindows) {
  const fs::path out = fs::path(TFS_TEST_OUTPUT_DIR) / "gui" / "clipping";
  fs::remove_all(out);
  fs::create_directories(out);
  {
    std::ofstream nrrd(out / "ct.nrrd", std::ios::binary);
    nrrd << "NRRD0004\ntype: int16\ndimension: 3\nsizes: 16 16 16\nencoding: raw\n"
            "endian: little\n\n";
    for (int i = 0; i < 16 * 16 * 16; ++i) {
      const auto v = static_cast<std::int16_t>(-1000 + (i * 37) % 4001);
      nrrd.write(reinterpret_cast<const char*>(&v), sizeof v);
    }
  }
  struct Run {
    const char* size;
    const char* args;
  };
  const Run runs[] = {
      {"1280x800", "--panel presets"},
      {"1280x800", "--panel render"},
      {"1280x800", "--panel camera"},
      {"1280x800", "--panel compare --compare filtering"},
      {"1280x800", "--pin 200,150"},
      {"1024x640", "--panel presets"},
      {"1024x640", "--panel render"},
      {"1024x640", "--panel camera"},
      {"1024x640", "--panel compare --compare filtering"},
      {"1024x640", "--pin 150,120"},
      {"1024x640", "--panel animation"},
      {"1024x640", "--panel labels"},
  };
  int n = 0;
  for (const Run& r : runs) {
    int rc = 0;
    const std::string shot = (out / ("shot" + std::to_string(n++) + ".png")).string();
    const std::string log =
        runCommand("TFS_CHECK_TEXT_CLIPPING=1 TFS_TEST_SHOW_SHORTCUTS=1 XDG_CONFIG_HOME='" +
                       (out / "config").string() +
                       "' bash '" TFS_SOURCE_DIR "/tests/gui/with_xvfb.sh' '" TFS_APP "' '" +
                       (out / "ct.nrrd").string() + "' --size " + r.size + " " + r.args +
                       " --screenshot '" + shot + "' --frames 2 2>&1",
                   rc);
    ASSERT_EQ(rc, 0) << log;
    EXPECT_NE(log.find("wrote " + shot), std::string::npos) << log;
    EXPECT_EQ(log.find("clipped text"), std::string::npos)
        << r.size << " " << r.args << " (" << shot << "):\n"
        << log;
  }
}

namespace {
/// The four numbers after `key` in `line` ("cpu 0.1 0.2 0.3 0.4").
bool numbersAfter(const std::string& line, const std::string& key, double out[4]) {
  const auto at = line.find(key);
  if (at == std::string::npos) {
    return false;
  }
  std::istringstream in(line.substr(at + key.size()));
  return static_cast<bool>(in >> out[0] >> out[1] >> out[2] >> out[3]);
}
}  // namespace

// Key taps shorter than a frame and a double-click with an 80 ms gap, while every frame takes
// 250 ms: the input queue hands ImGui each one (Debian's ImGui 1.86 lost them).
TEST(Gui, KeyTapsAndDoubleClicksWithinOneSlowFrameAreAllSeen) {
  const fs::path out = fs::path(TFS_TEST_OUTPUT_DIR) / "gui" / "taps";
  fs::remove_all(out);
  int rc = 0;
  const std::string log =
      runCommand("bash '" TFS_SOURCE_DIR "/tests/gui/tap_keys.sh' '" TFS_APP "' '" + out.string() +
                     "' -- synthetic:sphere:16 2>&1",
                 rc);
  ASSERT_EQ(rc, 0) << log;
  // GLFW's F5 .. F11: 294 .. 300; F5 twice.
  int seen[8] = {};
  std::istringstream lines(log);
  std::string line;
  int doubleClicks = 0;
  while (std::getline(lines, line)) {
    int key = 0;
    int frame = 0;
    if (std::sscanf(line.c_str(), "key %d frame %d", &key, &frame) == 2 && key >= 294 &&
        key <= 300) {
      ++seen[key - 294];
    }
    doubleClicks += line.rfind("double-click", 0) == 0 ? 1 : 0;
  }
  EXPECT_EQ(seen[0], 2) << "F5, tapped twice\n" << log;
  for (int k = 1; k < 7; ++k) {
    EXPECT_EQ(seen[k], 1) << "F" << (k + 5) << "\n" << log;
  }
  EXPECT_EQ(doubleClicks, 1) << log;
}

// Keys act on the view only when no dialog is open: "5" (the superior view) with the Open
// dialog up leaves the camera as it was; without the dialog it turns the view.
TEST(Gui, ADialogLeavesTheViewAsItIs) {
  const fs::path out = fs::path(TFS_TEST_OUTPUT_DIR) / "gui" / "dialog-keys";
  double elevation[2] = {0.0, 0.0};
  const char* modes[2] = {"with-dialog", "without-dialog"};
  for (int m = 0; m < 2; ++m) {
    int rc = 0;
    const std::string log =
        runCommand("bash '" TFS_SOURCE_DIR "/tests/gui/keys_under_dialog.sh' '" TFS_APP "' '" +
                       (out / modes[m]).string() + "' " + modes[m] + " -- synthetic:sphere:16 2>&1",
                   rc);
    ASSERT_EQ(rc, 0) << log;
    const auto at = log.find("elevation ");
    ASSERT_NE(at, std::string::npos) << log;
    elevation[m] = std::stod(log.substr(at + 10));
  }
  EXPECT_NEAR(elevation[0], 20.0, 1e-9) << "the dialog was open: the default camera stays";
  EXPECT_NEAR(elevation[1], 90.0, 1e-9) << "without it, 5 looks from above";
  // No haze over the view behind the dialog: a pixel of the view outside the dialog (1200, 60)
  // is the same in the screenshots with and without it.
  float pixel[2][3] = {};
  for (int m = 0; m < 2; ++m) {
    fs::path shot;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(out / modes[m], ec)) {
      if (e.path().filename().string().rfind("tfstudio-", 0) == 0) {
        shot = e.path();
      }
    }
    ASSERT_FALSE(shot.empty()) << "no F12 screenshot in " << (out / modes[m]).string();
    int w = 0;
    int h = 0;
    const std::vector<float> img = tfs::readImage(shot.string(), w, h);
    ASSERT_EQ(w, 1280);
    for (int c = 0; c < 3; ++c) {
      pixel[m][c] = img[(static_cast<std::size_t>(h - 1 - 60) * w + 1200) * 4 + c];
    }
  }
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(pixel[0][c], pixel[1][c], 0.02) << "channel " << c << ": the view was dimmed";
  }
}

TEST(Gui, ACtrlClickPinsThePixelAndThePanelAgreesWithTheCliProbe) {
  const fs::path out = fs::path(TFS_TEST_OUTPUT_DIR) / "gui" / "pin";
  fs::remove_all(out);
  const std::string band = TFS_SOURCE_DIR "/resources/presets/marschner-lobb-band.json";
  // Real X input: Ctrl+click at (780, 230) of the 1280x800 window, in the view (x 370..1280,
  // y 20..490 before the panel opens). The pin keeps its offset from the view's centre, so in the
  // narrowed view (x 370..850) it is the image's pixel (195, 210).
  int rc = 0;
  const std::string line = runCommand(
      "bash '" TFS_SOURCE_DIR "/tests/gui/pin_by_click.sh' '" TFS_APP "' '" + out.string() +
          "' 780 230 -- synthetic:marschner-lobb --tf '" + band + "' 2>&1",
      rc);
  ASSERT_EQ(rc, 0) << line;
  int w = 0;
  int h = 0;
  int x = 0;
  int y = 0;
  ASSERT_EQ(std::sscanf(line.c_str(), "probe size %dx%d pixel %d,%d", &w, &h, &x, &y), 4) << line;
  EXPECT_EQ(w, 480);
  EXPECT_EQ(h, 470);
  EXPECT_NEAR(x, 195, 1);
  EXPECT_NEAR(y, 210, 1);
  double panelCpu[4];
  double panelGpu[4];
  double panelIntegral[4];
  ASSERT_TRUE(numbersAfter(line, "cpu ", panelCpu)) << line;
  ASSERT_TRUE(numbersAfter(line, "gpu ", panelGpu)) << line;
  ASSERT_TRUE(numbersAfter(line, "integral ", panelIntegral)) << line;
  // The same pixel from the command line.
  const std::string cli =
      runCommand("'" TFS_APP "' probe synthetic:marschner-lobb --tf '" + band + "' --size " +
                     std::to_string(w) + "x" + std::to_string(h) + " --pixel " + std::to_string(x) +
                     "," + std::to_string(y) + " --no-table 2>&1",
                 rc);
  ASSERT_EQ(rc, 0) << cli;
  double cliCpu[4];
  double cliGpu[4];
  double cliIntegral[4];
  ASSERT_TRUE(numbersAfter(cli, "this discrete model): ", cliCpu)) << cli;
  ASSERT_TRUE(numbersAfter(cli, "(GPU, read back): ", cliGpu)) << cli;
  ASSERT_TRUE(numbersAfter(cli, "exact TF): ", cliIntegral)) << cli;
  for (int c = 0; c < 4; ++c) {
    EXPECT_NEAR(panelCpu[c], cliCpu[c], 2e-7) << "channel " << c;
    EXPECT_NEAR(panelGpu[c], cliGpu[c], 1e-4) << "channel " << c;
    EXPECT_NEAR(panelGpu[c], panelCpu[c], 1e-4) << "channel " << c;
    EXPECT_NEAR(panelIntegral[c], cliIntegral[c], 2e-7) << "channel " << c;
  }
  EXPECT_GT(panelCpu[3], 0.1) << "the pinned ray should cross the visible band: " << line;
}

// Files in the configuration folder that are not what they should be (a FIFO for settings.json,
// an autosave that is not JSON, an autosave named with a 24-digit process id) never hang or stop
// the app: each is moved aside as NAME.bad, the app starts with defaults and says so.
TEST(Gui, BadConfigurationFilesAreMovedAsideAndTheAppStarts) {
  const fs::path out = fs::path(TFS_TEST_OUTPUT_DIR) / "gui" / "badconfig";
  fs::remove_all(out);
  const fs::path dir = out / "config" / "tfstudio";
  fs::create_directories(dir / "autosave");
  const std::string env = "XDG_CONFIG_HOME='" + (out / "config").string() +
                          "' timeout 300 bash '" TFS_SOURCE_DIR "/tests/gui/with_xvfb.sh' '" TFS_APP
                          "' ";
  int rc = 0;
  runCommand("mkfifo '" + (dir / "settings.json").string() + "'", rc);
  ASSERT_EQ(rc, 0);
  {
    std::ofstream(dir / "autosave" / "session-999999.scene.json") << "this is not JSON {";
    std::ofstream(dir / "autosave" / "session-123456789012345678901234.scene.json") << "{}";
  }
  std::string log = runCommand(env +
                                   "synthetic:sphere:16 --size 640x400 --restore --remember "
                                   "--screenshot '" +
                                   (out / "a.png").string() + "' --frames 1 2>&1",
                               rc);
  ASSERT_EQ(rc, 0) << log;
  EXPECT_TRUE(fs::exists(dir / "settings.json.bad")) << log;
  EXPECT_TRUE(fs::exists(dir / "autosave" / "session-999999.scene.json.bad")) << log;
  EXPECT_NE(log.find("moved aside"), std::string::npos) << log;
  EXPECT_NE(log.find("the autosave is not restored"), std::string::npos) << log;
  // The next start reads the settings.json this one wrote at exit.
  ASSERT_TRUE(fs::is_regular_file(dir / "settings.json")) << log;
  log = runCommand(
      env + "--screenshot '" + (out / "b.png").string() + "' --frames 1 --remember 2>&1", rc);
  EXPECT_EQ(rc, 0) << log;
  EXPECT_EQ(log.find("moved aside"), std::string::npos) << log;
}

namespace {
/// Real X input: the crop box's handle on its x1 face dragged six voxels inward (by drag.sh, with
/// `env` before it) moves that face and leaves the camera as it was.
void dragTheCropHandle(const std::string& name, const std::string& env) {
  const fs::path out = fs::path(TFS_TEST_OUTPUT_DIR) / "gui" / name;
  fs::create_directories(out);
  const fs::path scene = out / "crop.scene.json";
  std::ofstream(scene) << R"({"format": "tfstudio.scene", "version": 1,
    "volume": {"path": "synthetic:sphere:32"}, "render": {"crop": [4, 24, 0, 32, 0, 32]}})";
  // Where the handle shows: the default camera on the view at x 370..1280, y 20..490 of the
  // 1280x800 window (the pin test's layout), the face's centre projected as the app does.
  const tfs::Volume v = tfs::makeSynthetic("synthetic:sphere:32");
  const tfs::CameraFrame f =
      tfs::inBoxFrame(tfs::resolveCamera(tfs::Camera{}, v.extent(), 910, 470), v.boxToDisplay());
  glm::dvec3 lo;
  glm::dvec3 hi;
  tfs::clipBounds(v.extent(), v.dims, std::array<double, 6>{4, 24, 0, 32, 0, 32}, lo, hi);
  glm::dvec3 face = 0.5 * (lo + hi);
  face.x = hi.x;
  glm::dvec3 inward = face;
  inward.x -= 6.0 * v.extent().x / v.dims[0];
  double px[2] = {};
  double py[2] = {};
  ASSERT_TRUE(f.project(face, px[0], py[0]) && f.project(inward, px[1], py[1]));
  const auto sx = [&](int i) { return static_cast<int>(std::lround(370.0 + px[i])); };
  const auto sy = [&](int i) { return static_cast<int>(std::lround(20.0 + 470.0 - py[i])); };
  const double pixelsPerVoxel = std::hypot(px[1] - px[0], py[1] - py[0]) / 6.0;
  ASSERT_GT(pixelsPerVoxel, 2.0) << "the face is seen nearly edge-on: pick another";
  int rc = 0;
  const std::string log =
      runCommand(env + " bash '" TFS_SOURCE_DIR "/tests/gui/drag.sh' '" TFS_APP "' '" +
                     (out / "run").string() + "' " + std::to_string(sx(0)) + " " +
                     std::to_string(sy(0)) + " " + std::to_string(sx(1)) + " " +
                     std::to_string(sy(1)) + " -- --scene '" + scene.string() + "' 2>&1",
                 rc);
  ASSERT_EQ(rc, 0) << log;
  double crop[6] = {};
  const auto at = log.find("crop ");
  ASSERT_NE(at, std::string::npos) << log;
  ASSERT_EQ(std::sscanf(log.c_str() + at, "crop %lf %lf %lf %lf %lf %lf", &crop[0], &crop[1],
                        &crop[2], &crop[3], &crop[4], &crop[5]),
            6)
      << log;
  // To within the rounding of the two ends to whole pixels.
  EXPECT_NEAR(crop[1], 18.0, 1.5 / pixelsPerVoxel) << log;
  EXPECT_EQ(crop[0], 4.0) << log;
  EXPECT_EQ(crop[3], 32.0) << log;
  double azimuth = 0.0;
  double elevation = 0.0;
  const auto cam = log.find("camera ");
  ASSERT_NE(cam, std::string::npos) << log;
  ASSERT_EQ(std::sscanf(log.c_str() + cam, "camera %lf %lf", &azimuth, &elevation), 2) << log;
  EXPECT_EQ(azimuth, tfs::Camera{}.azimuth) << "the drag turned the camera";
  EXPECT_EQ(elevation, tfs::Camera{}.elevation);
}
}  // namespace

// The handle takes the press, not the orbit.
TEST(Gui, DraggingACropHandleMovesItsFaceAndNotTheCamera) { dragTheCropHandle("crop-drag", ""); }

// Press, drag and release within one 250 ms frame: the press is seen where it was made (on the
// handle), and the drag reaches the release point before the release.
TEST(Gui, ACropDragWithinOneSlowFrameStillMovesTheFace) {
  dragTheCropHandle("crop-drag-quick", "TFS_TEST_SLOW_FRAMES_MS=250 DRAG_QUICK=1");
}

// A double-click on the editor's value x gradient canvas adds a triangle over the boundary there,
// and the TF the session saves at exit carries it (version 2).
TEST(Gui, ADoubleClickOnTheGradientCanvasAddsATriangleThatTheSessionKeeps) {
  const fs::path out = fs::path(TFS_TEST_OUTPUT_DIR) / "gui" / "gradient-canvas";
  fs::create_directories(out);
  // The 1280x800 layout: the editor at x 370..1280, y 490..780; its 2D canvas, under the name
  // row (with the Curves / Value x gradient switch) and the widget row, spans x 378..1272,
  // y 567..685 (docs/images/gradient-histogram.png is that panel). Its middle: half the data
  // range, half the largest g.
  const int x = 825;
  const int y = 626;
  int rc = 0;
  const std::string log =
      runCommand("DRAG_DOUBLE=1 bash '" TFS_SOURCE_DIR "/tests/gui/drag.sh' '" TFS_APP "' '" +
                     (out / "run").string() + "' " + std::to_string(x) + " " + std::to_string(y) +
                     " " + std::to_string(x) + " " + std::to_string(y) +
                     " -- synthetic:marschner-lobb:32 --editor gradient 2>&1",
                 rc);
  ASSERT_EQ(rc, 0) << log;
  const auto at = log.find("widget triangle ");
  ASSERT_NE(at, std::string::npos) << "no triangle saved:\n" << log;
  double c = 0.0;
  double w = 0.0;
  double g0 = 0.0;
  double g1 = 0.0;
  ASSERT_EQ(std::sscanf(log.c_str() + at, "widget triangle %lf %lf %lf %lf", &c, &w, &g0, &g1), 4)
      << log;
  const tfs::Volume v = tfs::makeSynthetic("synthetic:marschner-lobb:32");
  const double gMax = tfs::computeBlockRanges(v).gradientMax;
  EXPECT_NEAR(c, 0.5 * (v.range[0] + v.range[1]), 0.08 * (v.range[1] - v.range[0])) << log;
  EXPECT_NEAR(g0, 0.25 * gMax, 0.08 * gMax) << log;
  EXPECT_NEAR(g1, 0.75 * gMax, 0.2 * gMax) << log;
  EXPECT_GT(w, 0.0);
}
