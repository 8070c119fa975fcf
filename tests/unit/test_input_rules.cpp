// The checked entry points every input goes through (docs/robustness.md): numbers and their
// ranges, outputs, strings in generated scripts, file names in JSON, orientation matrices and
// TF positions at the limits.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "renderer/core/checked_number.h"
#include "renderer/core/error.h"
#include "renderer/core/output_file.h"
#include "renderer/core/setting_ranges.h"
#include "renderer/core/text_util.h"
#include "renderer/formats/scene/python_literal.h"
#include "renderer/formats/scene/scene_io.h"
#include "renderer/formats/volume/volume_loader.h"
#include "renderer/render/setting_fields.h"
#include "renderer/tf/transfer_function.h"
#include "test_support.h"

namespace tfs {
namespace {
namespace fs = std::filesystem;
using test::expectContains;
using test::messageOf;

TEST(CheckedNumber, RefusesJunkNonFiniteAndOutOfRange) {
  const NumberRange unit{0.0, 1.0};
  EXPECT_DOUBLE_EQ(parseNumber("0.25", "--x", unit), 0.25);
  EXPECT_DOUBLE_EQ(parseNumber("+1", "--x", unit), 1.0);
  for (const char* bad : {"", "0.5x", " 0.5", "0x1", "nan", "inf", "-inf", "1e400", "2", "-0.1"}) {
    expectContains(messageOf<InputError>([&] { parseNumber(bad, "--x", unit); }), "--x");
  }
  EXPECT_EQ(parseInteger("2147483647", "--n", 0, 1LL << 40), 2147483647);
  for (const char* bad : {"4294967296", "99999999999999999999999", "1.5", "-1", "3x", ""}) {
    expectContains(messageOf<InputError>([&] { parseInteger(bad, "--n", 0, 1LL << 31); }), "--n");
  }
  EXPECT_FALSE((NumberRange{0.0, 1.0, true}).contains(0.0));
  EXPECT_FALSE(unit.contains(std::nan("")));
}

TEST(SettingRanges, EveryDefaultLiesInItsRangeAndTheNamesAreUnique) {
  for (const SettingRange& s : ranges::kAll) {
    EXPECT_TRUE(s.range.contains(s.fallback)) << s.name;
    EXPECT_TRUE(std::isfinite(s.range.lo) && std::isfinite(s.range.hi)) << s.name;
    for (const SettingRange& t : ranges::kAll) {
      EXPECT_TRUE(&s == &t || std::string(s.name) != t.name) << s.name;
    }
  }
  // The defaults of the models are the table's.
  EXPECT_EQ(RenderSettings{}.step, ranges::kStep.fallback);
  EXPECT_EQ(Shading{}.ambient, ranges::kAmbient.fallback);
  EXPECT_EQ(Shading{}.shininess, ranges::kShininess.fallback);
  EXPECT_EQ(Camera{}.zoom, ranges::kZoom.fallback);
  EXPECT_EQ(Camera{}.elevation, ranges::kElevation.fallback);
}

// The GUI's sliders take their span from the table: inside the range (a slider never offers a
// value the table refuses), around the default, and for the anisotropy nearly all of (-1, 1).
TEST(SettingRanges, EverySliderSpanLiesInItsRange) {
  int sliders = 0;
  for (const SettingRange& s : ranges::kAll) {
    if (s.slider.lo == s.slider.hi) {
      continue;
    }
    ++sliders;
    EXPECT_LT(s.slider.lo, s.slider.hi) << s.name;
    EXPECT_TRUE(s.range.contains(s.slider.lo) && s.range.contains(s.slider.hi)) << s.name;
    EXPECT_TRUE(s.fallback >= s.slider.lo && s.fallback <= s.slider.hi) << s.name;
    EXPECT_TRUE(!s.logarithmic || s.slider.lo > 0.0) << s.name;
    const FieldInfo* f = findField(s.name);
    ASSERT_NE(f, nullptr) << s.name;
    EXPECT_EQ(f->slider.lo, s.slider.lo) << s.name;
    EXPECT_EQ(f->slider.hi, s.slider.hi) << s.name;
  }
  EXPECT_EQ(sliders, 9);
  EXPECT_LE(ranges::kAnisotropy.slider.lo, -0.99);
  EXPECT_GE(ranges::kAnisotropy.slider.hi, 0.99);
}

TEST(SettingRanges, ASceneRefusesWhatTheCliRefuses) {
  // The same value is refused by the scene reader, with the range in the message.
  const nlohmann::json render = {{"shading", {{"ambient", 1e300}}}};
  expectContains(messageOf<InputError>([&] { renderSettingsFromJson(render, "s.json", {}); }),
                 "s.json: render.shading.ambient: expected a number in [0, 100]");
  const nlohmann::json bg = {{"background", {2, 0, 0}}};
  expectContains(messageOf<InputError>([&] { renderSettingsFromJson(bg, "s.json", {}); }),
                 "render.background[0]");
  const nlohmann::json cam = {{"zoom", 0}};
  expectContains(messageOf<InputError>([&] { cameraFromJson(cam, "s.json", {}); }), "camera.zoom");
}

TEST(OutputFile, ADeviceIsWrittenThroughNeverReplaced) {
  const OutputTarget t = checkOutput("/dev/null");
  EXPECT_TRUE(t.stream);
  writeOutput("/dev/null", "x", 1);
  struct stat st {};
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
}

TEST(OutputFile, ASymlinkIsFollowedAndStaysALink) {
  const fs::path dir = test::scratchDir();
  fs::create_directories(dir / "real");
  std::ofstream(dir / "real" / "t.txt") << "old";
  fs::create_symlink("real/t.txt", dir / "link.txt");
  writeOutput((dir / "link.txt").string(), "new", 3);
  EXPECT_TRUE(fs::is_symlink(dir / "link.txt"));
  std::ifstream in(dir / "real" / "t.txt");
  std::string text;
  in >> text;
  EXPECT_EQ(text, "new");
  // A dangling link: the file it names is made.
  fs::create_symlink("real/made.txt", dir / "dangling.txt");
  writeOutput((dir / "dangling.txt").string(), "m", 1);
  EXPECT_TRUE(fs::is_regular_file(dir / "real" / "made.txt"));
  EXPECT_TRUE(fs::is_symlink(dir / "dangling.txt"));
}

TEST(OutputFile, AFolderAMissingFolderAndAFifoWithoutReaderAreRefused) {
  const fs::path dir = test::scratchDir();
  expectContains(messageOf<InputError>([&] { checkOutput(dir.string()); }), "is a folder");
  expectContains(messageOf<InputError>([&] { checkOutput((dir / "no" / "x.png").string()); }),
                 "does not exist");
  const fs::path fifo = dir / "out.fifo";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_TRUE(checkOutput(fifo.string()).stream);
  expectContains(messageOf<InputError>([&] { writeOutput(fifo.string(), "x", 1); }),
                 "no process reads");
  EXPECT_TRUE(fs::is_fifo(fifo));
}

TEST(PythonLiteral, EveryStringRoundTripsThroughOnePrintableLiteral) {
  const std::string names[] = {"plain",    "new\nline",    "cr\rlf",   "q'uo\"te",
                               "b\\s\\",   "\x01\x1f\x7f", "\xc3\xa9", "\xf0\x9f\x98\x80",
                               "\xe9\xe8", "\xed\xa0\x80", "\xc0\xaf", std::string("a\0b", 3)};
  for (const std::string& n : names) {
    const std::string lit = pyStr(n);
    for (const char c : lit) {
      EXPECT_TRUE(c >= 0x20 && c < 0x7f) << lit;
    }
    std::string back;
    ASSERT_TRUE(pyStrDecode(lit, back)) << lit;
    EXPECT_EQ(back, n) << lit;
  }
  EXPECT_EQ(pyStr("\xe9"), "'\\udce9'");  // what os.fsdecode(b'\xe9') gives
  EXPECT_EQ(pyStr("\xc3\xa9"), "'\\xe9'");
  EXPECT_EQ(pyNum(1.0, "x"), "1.0");
  expectContains(messageOf<InputError>([] { pyNum(std::nan(""), "the camera"); }),
                 "the camera is not a finite number");
}

TEST(JsonSafe, BytesThatAreNotUtf8SurviveAJsonRoundTrip) {
  const std::string names[] = {"plain/é.nrrd", "latin\xe9.nrrd", "\xff\xfe", "\xe2\x82", "ok"};
  for (const std::string& n : names) {
    const std::string safe = detail::jsonSafe(n);
    const nlohmann::json j = safe;
    const std::string text = j.dump();  // throws type_error.316 on invalid UTF-8
    EXPECT_EQ(detail::fromJsonSafe(nlohmann::json::parse(text).get<std::string>()), n);
  }
  EXPECT_EQ(detail::jsonSafe("plain/é.nrrd"), "plain/é.nrrd");
}

TEST(Orientation, ASingularMatrixFallsBackToTheVoxelFrameWithAWarning) {
  const fs::path dir = test::scratchDir();
  const std::string header =
      "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 2 2 2\nencoding: raw\nspace: "
      "left-posterior-superior\nspace directions: (1,0,0) (1,0,0) (0,0,1)\n\n";
  {
    std::ofstream f(dir / "p.nrrd", std::ios::binary);
    f << header << std::string(8, '\x40');
  }
  const Volume v = loadVolume((dir / "p.nrrd").string());
  EXPECT_FALSE(v.oriented);
  ASSERT_FALSE(v.warnings.empty());
  expectContains(v.warnings.back(), "singular");
  const glm::dmat3 m = v.boxToDisplay();
  for (int c = 0; c < 3; ++c) {
    for (int r = 0; r < 3; ++r) {
      EXPECT_TRUE(std::isfinite(m[c][r]));
    }
  }
}

TEST(TransferFunctionSpan, PositionsWhoseSpanOverflowsADoubleAreRefused) {
  TransferFunction tf = TransferFunction::defaultRamp(0.0, 1.0);
  tf.opacity = {{-9e307, 0.5}, {9e307, 0.5}};
  expectContains(messageOf<InputError>([&] { tf.validate("w.json"); }),
                 "w.json: the positions span");
  tf.opacity = {{-1e299, 0.5}, {1e299, 0.5}};
  EXPECT_NO_THROW(tf.validate("w.json"));
}

TEST(FloatSpan, DataAFloatCannotSpanIsRefusedWithTheNumbers) {
  const fs::path dir = test::scratchDir();
  {
    std::ofstream f(dir / "w.raw", std::ios::binary);
    const float v[2] = {-3e38f, 3e38f};
    f.write(reinterpret_cast<const char*>(v), sizeof v);
  }
  RawSpec raw;
  raw.dims = {2, 1, 1};
  raw.type = VoxelType::Float32;
  expectContains(messageOf<InputError>([&] { loadVolume((dir / "w.raw").string(), raw); }),
                 "more than a 32-bit float holds");
}

}  // namespace
}  // namespace tfs
