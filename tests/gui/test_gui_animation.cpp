// The Animation tab end to end: the real app under Xvfb opens an animation file, shows the
// interpolated view at a time, and exports the movie on its own thread; the frames equal the
// movie command's, and the view equals `render --scene` of that time's scene.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "gui_test_support.h"
#include "renderer/image/image_io.h"

namespace fs = std::filesystem;

namespace {
using tfs::test::runCommand;

void writeFile(const fs::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
}

double maxDifference(const std::vector<float>& a, const std::vector<float>& b) {
  double worst = a.size() == b.size() ? 0.0 : 1e9;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    worst = std::max(worst, static_cast<double>(std::abs(a[i] - b[i])));
  }
  return worst;
}

}  // namespace

TEST(GuiAnimation, TheTabShowsTheInterpolatedViewAndExportsTheMoviesFrames) {
  const fs::path out = fs::path(TFS_TEST_OUTPUT_DIR) / "gui" / "animation";
  fs::remove_all(out);
  fs::create_directories(out / "gui");
  fs::create_directories(out / "cli");
  writeFile(out / "a.scene.json", R"({"format": "tfstudio.scene", "version": 1,
    "volume": {"path": "synthetic:marschner-lobb:32"},
    "transferFunction": {"space": "normalized", "referenceStep": 1,
      "color": [{"x": 0, "rgb": [1, 0.3, 0.1]}, {"x": 1, "rgb": [1, 1, 0.5]}],
      "opacity": [{"x": 0.2, "alpha": 0}, {"x": 0.8, "alpha": 0.4}]},
    "render": {"background": [0.05, 0.05, 0.1]},
    "camera": {"azimuth": -40, "elevation": 10, "zoom": 1}})");
  writeFile(out / "b.scene.json", R"({"format": "tfstudio.scene", "version": 1,
    "volume": {"path": "synthetic:marschner-lobb:32"},
    "transferFunction": {"space": "normalized", "referenceStep": 0.5,
      "color": [{"x": 0, "rgb": [0.1, 0.4, 1]}, {"x": 1, "rgb": [0.8, 1, 1]}],
      "opacity": [{"x": 0.4, "alpha": 0}, {"x": 0.9, "alpha": 0.3}]},
    "render": {"background": [0.2, 0.1, 0.05], "shading": {"enabled": true}},
    "camera": {"azimuth": 50, "elevation": 30, "zoom": 1.5}})");
  writeFile(out / "anim.json", R"({"format": "tfstudio.animation", "version": 1, "fps": 10,
    "size": [64, 48], "keyframes": [{"time": 0, "scene": "a.scene.json"},
                                    {"time": 1, "scene": "b.scene.json"}]})");
  int rc = 0;
  const std::string log = runCommand(
      "XDG_CONFIG_HOME='" + (out / "config").string() +
          "' bash '" TFS_SOURCE_DIR "/tests/gui/with_xvfb.sh' '" TFS_APP "' --animation '" +
          (out / "anim.json").string() + "' --animation-time 0.5 --panel animation " +
          "--export-movie '" + (out / "gui" / "f%04d.png").string() + "' --screenshot '" +
          (out / "shot.png").string() + "' --size 960x700 --frames 3 2>&1",
      rc);
  ASSERT_EQ(rc, 0) << log;
  EXPECT_NE(log.find("wrote " + (out / "gui" / "f%04d.png").string() + " (11 frames"),
            std::string::npos)
      << log;
  const std::string cliLog =
      runCommand("'" TFS_APP "' movie --animation '" + (out / "anim.json").string() + "' -o '" +
                     (out / "cli" / "f%04d.png").string() + "' --write-scenes '" +
                     (out / "cli" / "s%04d.scene.json").string() + "' 2>&1",
                 rc);
  ASSERT_EQ(rc, 0) << cliLog;
  // Every frame the GUI exported is the movie command's, to the last bit.
  for (int k = 0; k <= 10; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "f%04d.png", k);
    int w1 = 0, h1 = 0, w2 = 0, h2 = 0;
    const auto g = tfs::readImage((out / "gui" / name).string(), w1, h1);
    const auto c = tfs::readImage((out / "cli" / name).string(), w2, h2);
    ASSERT_EQ(w1, 64);
    ASSERT_EQ(h1, 48);
    EXPECT_EQ(maxDifference(g, c), 0.0) << name;
  }
  EXPECT_FALSE(fs::exists(out / "gui" / "f0011.png"));

  // The view at 0.5 s is frame 5's scene, rendered at the view's size.
  const auto pos = log.find("layout: view");
  ASSERT_NE(pos, std::string::npos) << log;
  std::istringstream in(log.substr(pos + 12));
  float v[4];
  in >> v[0] >> v[1] >> v[2] >> v[3];
  const fs::path cli = out / "cli" / "view.exr";
  const std::string size =
      std::to_string(static_cast<int>(v[2])) + "x" + std::to_string(static_cast<int>(v[3]));
  const std::string renderLog =
      runCommand("'" TFS_APP "' render --scene '" + (out / "cli" / "s0005.scene.json").string() +
                     "' --size " + size + " -o '" + cli.string() + "' 2>&1",
                 rc);
  ASSERT_EQ(rc, 0) << renderLog;
  int gw = 0, gh = 0, cw = 0, ch = 0;
  const auto gui = tfs::readImage((out / "shot.png").string(), gw, gh);
  const auto img = tfs::readImage(cli.string(), cw, ch);
  const int vx = static_cast<int>(v[0]);
  const int vy = static_cast<int>(v[1]);
  constexpr int kMarkerCorner = 96;  // the orientation marker in the bottom-right corner
  double worst = 0.0;
  long long lit = 0;
  long long compared = 0;
  for (int y = 0; y < ch; ++y) {
    for (int x = 0; x < cw; ++x) {
      if (x >= cw - kMarkerCorner && y >= ch - kMarkerCorner) {
        continue;
      }
      const float* c = &img[(static_cast<std::size_t>(ch - 1 - y) * cw + x) * 4];
      const float* g = &gui[(static_cast<std::size_t>(gh - 1 - (vy + y)) * gw + vx + x) * 4];
      for (int k = 0; k < 3; ++k) {
        worst = std::max(worst, static_cast<double>(std::abs(c[k] - g[k])));
      }
      lit += c[0] + c[1] + c[2] > 0.6f ? 1 : 0;
      ++compared;
    }
  }
  EXPECT_GT(lit, compared / 50) << "the volume is in view";
  EXPECT_LE(worst, 1.0 / 255.0 + 1e-6) << "the view at 0.5 s vs render --scene of frame 5";
}

// Keyframes with labels: the GUI opens the map with the animation and exports the frames the
// movie command makes, label colour and all.
TEST(GuiAnimation, AMovieOfLabelledKeyframesIsTheMovieCommands) {
  const fs::path out = fs::path(TFS_TEST_OUTPUT_DIR) / "gui" / "animation-labels";
  fs::remove_all(out);
  fs::create_directories(out);
  const std::string scene = R"({"format": "tfstudio.scene", "version": 1,
    "volume": {"path": "synthetic:marschner-lobb:32",
      "labels": {"path": "synthetic:constant:32,32,32:1",
                 "table": {"labels": [{"id": 1, "name": "one", "color": [0, 1, 0]}]}}},
    "transferFunction": {"space": "normalized", "referenceStep": 1,
      "color": [{"x": 0, "rgb": [1, 0.3, 0.1]}, {"x": 1, "rgb": [1, 1, 0.5]}],
      "opacity": [{"x": 0.2, "alpha": 0}, {"x": 0.8, "alpha": 0.4}]},
    "camera": {"azimuth": AZ, "elevation": 10, "zoom": 1}})";
  for (const auto& [name, azimuth] : {std::pair{"a", "-40"}, std::pair{"b", "50"}}) {
    std::string text = scene;
    text.replace(text.find("AZ"), 2, azimuth);
    writeFile(out / (std::string(name) + ".scene.json"), text);
  }
  writeFile(out / "anim.json", R"({"format": "tfstudio.animation", "version": 1, "fps": 10,
    "size": [64, 48], "keyframes": [{"time": 0, "scene": "a.scene.json"},
                                    {"time": 0.3, "scene": "b.scene.json"}]})");
  int rc = 0;
  const std::string log = runCommand(
      "XDG_CONFIG_HOME='" + (out / "config").string() +
          "' bash '" TFS_SOURCE_DIR "/tests/gui/with_xvfb.sh' '" TFS_APP "' --animation '" +
          (out / "anim.json").string() + "' --panel animation --export-movie '" +
          (out / "g%04d.png").string() + "' --screenshot '" + (out / "shot.png").string() +
          "' --size 960x700 --frames 3 2>&1",
      rc);
  ASSERT_EQ(rc, 0) << log;
  ASSERT_NE(log.find("wrote " + (out / "g%04d.png").string() + " (4 frames"), std::string::npos)
      << log;
  const std::string cliLog =
      runCommand("'" TFS_APP "' movie --animation '" + (out / "anim.json").string() + "' -o '" +
                     (out / "c%04d.png").string() + "' 2>&1",
                 rc);
  ASSERT_EQ(rc, 0) << cliLog;
  for (int k = 0; k <= 3; ++k) {
    char gui[32];
    char cli[32];
    std::snprintf(gui, sizeof gui, "g%04d.png", k);
    std::snprintf(cli, sizeof cli, "c%04d.png", k);
    int w1 = 0, h1 = 0, w2 = 0, h2 = 0;
    const auto g = tfs::readImage((out / gui).string(), w1, h1);
    const auto c = tfs::readImage((out / cli).string(), w2, h2);
    ASSERT_EQ(w1, w2);
    EXPECT_EQ(maxDifference(g, c), 0.0) << gui;
    if (k == 0) {
      // The centre: label 1's green, not the TF's orange.
      const float* p = &g[(static_cast<std::size_t>(h1 / 2) * w1 + w1 / 2) * 4];
      EXPECT_EQ(p[0], 0.0f);
      EXPECT_GT(p[1], 0.5f);
    }
  }
}

// Real clicks: "Add keyframe", an orbit in the view, "Add keyframe" again: two keyframes, 2 s
// apart (the slider moves a segment on after each), with the two cameras.
TEST(GuiAnimation, AddKeyframeTakesTheViewAndTheNextGoesASegmentLater) {
  const fs::path out = fs::path(TFS_TEST_OUTPUT_DIR) / "gui" / "animation-clicks";
  int rc = 0;
  // "Add keyframe" at 1280x800 with a volume's five lines of facts above the tabs.
  const std::string log =
      runCommand("bash '" TFS_SOURCE_DIR "/tests/gui/animation_clicks.sh' '" TFS_APP "' '" +
                     out.string() + "' 54 152 -- synthetic:marschner-lobb:32 2>&1",
                 rc);
  ASSERT_EQ(rc, 0) << log;
  std::istringstream in(log);
  std::string word;
  std::vector<std::array<double, 2>> keys;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream l(line);
    double t = 0.0;
    double azimuth = 0.0;
    if (l >> word && word == "keyframe" && l >> t >> azimuth) {
      keys.push_back({t, azimuth});
    }
  }
  ASSERT_EQ(keys.size(), 2u) << log;
  EXPECT_DOUBLE_EQ(keys[0][0], 0.0);
  EXPECT_DOUBLE_EQ(keys[1][0], 2.0);
  EXPECT_GT(std::abs(keys[1][1] - keys[0][1]), 5.0) << "the orbit between the two: " << log;
}

TEST(GuiAnimation, CancelStopsTheExportAndLeavesNoFrames) {
  // A 30-second animation exported as PNG frames from the tab; Cancel (at 1280x800 on the row of
  // the export's progress bar) once the first frames are on disk: the export stops, says so,
  // and removes what it wrote, as `tfstudio movie` does when interrupted.
  const fs::path work = fs::path(TFS_TEST_OUTPUT_DIR) / "gui" / "animation-cancel";
  const fs::path out = work.string() + "-frames";
  fs::remove_all(out);
  fs::create_directories(out);  // the export writes into a folder that exists, as `movie` does
  const fs::path anim = work.string() + ".animation.json";
  writeFile(anim, R"({"format": "tfstudio.animation", "version": 1, "fps": 30, "size": [256, 256],
    "keyframes": [
      {"time": 0, "scene": {"format": "tfstudio.scene", "version": 1,
        "volume": {"path": "synthetic:sphere:64"}, "camera": {"azimuth": 0}}},
      {"time": 30, "scene": {"format": "tfstudio.scene", "version": 1,
        "volume": {"path": "synthetic:sphere:64"}, "camera": {"azimuth": 360}}}]})");
  int rc = 0;
  const std::string log = runCommand(
      "bash '" TFS_SOURCE_DIR "/tests/gui/cancel_export.sh' '" TFS_APP "' '" + work.string() +
          "' '" + out.string() + "' 331 380 -- --animation '" + anim.string() +
          "' --panel animation --export-movie '" + (out / "f%04d.png").string() + "' 2>&1",
      rc);
  ASSERT_EQ(rc, 0) << log;
  EXPECT_NE(log.find("export cancelled: nothing was written"), std::string::npos) << log;
  EXPECT_NE(log.find("files left: 0"), std::string::npos) << log;
  EXPECT_EQ(log.find("frames before the click: 0"), std::string::npos) << log;
}
