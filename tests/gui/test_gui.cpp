// End-to-end: the real app under Xvfb takes a screenshot of itself; the image must show the
// editor and a non-empty volume region.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>

#include "renderer/image/image_io.h"

namespace fs = std::filesystem;

namespace {
std::string run(const std::string& cmd, int& rc) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) {
    rc = -1;
    return out;
  }
  char buf[512];
  while (fgets(buf, sizeof buf, p) != nullptr) {
    out += buf;
  }
  const int status = pclose(p);
  rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
}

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
                          "' xvfb-run -a -s '-screen 0 1280x800x24' '" TFS_APP
                          "' synthetic:marschner-lobb --screenshot '" +
                          png.string() + "' --frames 5 2>&1";
  int rc = 0;
  const std::string log = run(cmd, rc);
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
  const std::string log = run("xvfb-run -a -s '-screen 0 1280x800x24' '" TFS_APP
                              "' /nonexistent.nrrd --screenshot /tmp/never.png --frames 1 2>&1",
                              rc);
  EXPECT_EQ(rc, 2) << log;
  EXPECT_NE(log.find("/nonexistent.nrrd: no such file"), std::string::npos) << log;
}

TEST(Gui, NoDisplaySaysHowToRenderHeadless) {
  int rc = 0;
  const std::string log =
      run("env -u DISPLAY -u WAYLAND_DISPLAY '" TFS_APP "' synthetic:sphere 2>&1", rc);
  EXPECT_EQ(rc, 3) << log;
  EXPECT_NE(log.find("tfstudio render"), std::string::npos) << log;
}

// A frame that throws (here one the app is told to throw, as a shader that fails to build would)
// shows the error, and the app goes on: it still renders its full-quality frames, takes its
// screenshot and exits 0.
TEST(Gui, ExceptionInAFrameIsShownAndTheAppKeepsRunning) {
  const fs::path out = fs::path(TFS_TEST_OUTPUT_DIR) / "gui";
  fs::create_directories(out);
  const fs::path png = out / "after-frame-error.png";
  fs::remove(png);
  int rc = 0;
  const std::string log =
      run("TFS_TEST_THROW_AT_FRAME=3 XDG_CONFIG_HOME='" + (out / "config").string() +
              "' xvfb-run -a -s '-screen 0 1280x800x24' '" TFS_APP
              "' synthetic:marschner-lobb:32 --screenshot '" +
              png.string() + "' --frames 3 2>&1",
          rc);
  EXPECT_EQ(rc, 0) << log;
  EXPECT_NE(log.find("error (shown in the window): injected test failure"), std::string::npos)
      << log;
  EXPECT_TRUE(fs::exists(png)) << log;
}
