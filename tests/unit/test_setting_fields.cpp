// The field tables: every setting once, and every reader and writer that walks them keeps it.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "app/render_options.h"
#include "renderer/core/error.h"
#include "renderer/core/setting_ranges.h"
#include "renderer/formats/scene/scene_io.h"
#include "renderer/render/setting_fields.h"
#include "tests/support/field_values.h"

namespace tfs {
namespace {

template <typename T>
void expectWellFormed(std::span<const Field<T>> fields, std::set<std::string>& names,
                      std::set<std::string>& flags) {
  for (const auto& f : fields) {
    EXPECT_TRUE(names.insert(f.name).second) << "two fields called " << f.name;
    if (*f.flag != '\0') {
      EXPECT_TRUE(flags.insert(f.flag).second) << "two fields with " << f.flag;
    }
    EXPECT_FALSE(fieldProblem(f, f.get(T{}))) << f.name << ": the default is refused";
    EXPECT_NE(std::string(f.help), "") << f.name;
    EXPECT_NE(std::string(f.label), "") << f.name;
    EXPECT_EQ(findField(f.name), &f);
    // A numeric field's range and flag are its row of setting_ranges.h.
    for (const SettingRange& r : ranges::kAll) {
      if (std::string(r.name) == f.name) {
        EXPECT_EQ(std::string(r.flag), f.flag) << f.name;
        EXPECT_EQ(r.range.lo, f.range.lo) << f.name;
        EXPECT_EQ(r.range.hi, f.range.hi) << f.name;
      }
    }
  }
}

TEST(SettingFields, NamesAndFlagsAreUniqueAndEveryDefaultIsValid) {
  std::set<std::string> names;
  std::set<std::string> flags;
  expectWellFormed(renderFields(), names, flags);
  expectWellFormed(cameraFields(), names, flags);
}

template <typename T>
void expectEachFieldMovesItsMember(std::span<const Field<T>> fields) {
  for (const auto& f : fields) {
    T s{};
    const FieldValue other = test::otherValue(f, f.get(s));
    ASSERT_FALSE(fieldProblem(f, other)) << f.name;
    f.set(s, other);
    EXPECT_FALSE(s == T{}) << f.name << " changes nothing";
    EXPECT_EQ(f.get(s), other) << f.name;
  }
}

TEST(SettingFields, EachFieldReadsAndWritesItsOwnMember) {
  expectEachFieldMovesItsMember(renderFields());
  expectEachFieldMovesItsMember(cameraFields());
  // Every field set at once: no two share a member, so each keeps its value.
  const auto s = test::awayFromDefaults(renderFields());
  for (const auto& f : renderFields()) {
    EXPECT_EQ(f.get(s), test::otherValue(f, f.get(RenderSettings{}))) << f.name;
  }
  // A member added to the structs needs its row in the table (and then every reader, writer and
  // round-trip test has it). Update the sizes here once the row is there.
  EXPECT_EQ(sizeof(RenderSettings), 184u) << "RenderSettings changed: is each member a field?";
  EXPECT_EQ(sizeof(Camera), 56u) << "Camera changed: is each member a field?";
}

TEST(SettingFields, EverySettingSurvivesASceneRoundTrip) {
  Scene scene;
  scene.volume.path = "synthetic:sphere:8";
  scene.settings = test::awayFromDefaults(renderFields());
  scene.camera = test::awayFromDefaults(cameraFields());
  const Scene back = sceneFromJson(nlohmann::json::parse(sceneToJson(scene).dump()), "x.json");
  EXPECT_TRUE(back.settings == scene.settings);
  EXPECT_TRUE(back.camera == scene.camera);
  for (const auto& f : renderFields()) {
    EXPECT_EQ(f.get(back.settings), f.get(scene.settings)) << f.name;
  }
}

TEST(SettingFields, EveryFlagReadsBackWhatItWrites) {
  for (const auto& f : renderFields()) {
    if (*f.flag != '\0') {
      const FieldValue v = test::otherValue(f, f.get(RenderSettings{}));
      EXPECT_EQ(parseFieldText(f, fieldText(f, v)), v) << f.flag << " " << fieldText(f, v);
    }
  }
}

TEST(SettingFields, TheCommandLineSetsEveryFieldWithAFlag) {
  RenderSettings want;
  Camera wantCamera;
  std::vector<std::string> args;
  for (const auto& f : renderFields()) {
    if (*f.flag != '\0') {
      const FieldValue v = test::otherValue(f, f.get(want));
      f.set(want, v);
      args.insert(args.end(), {f.flag, fieldText(f, v)});
    }
  }
  for (const auto& f : cameraFields()) {
    if (*f.flag != '\0') {
      const FieldValue v = test::otherValue(f, f.get(wantCamera));
      f.set(wantCamera, v);
      args.insert(args.end(), {f.flag, fieldText(f, v)});
    }
  }
  CLI::App cli;
  app::RenderOptions o;
  app::addRenderOptions(cli, o);
  std::reverse(args.begin(), args.end());  // CLI11 takes them last first
  cli.parse(args);
  EXPECT_TRUE(app::resolveSettings(o) == want);
  EXPECT_TRUE(app::cameraFromOptions(o) == wantCamera);
}

TEST(SettingFields, TheCommandLineRefusesWhatTheSceneRefuses) {
  for (const auto& f : renderFields()) {
    if (f.type == FieldType::Number && *f.flag != '\0') {
      const std::string bad = std::to_string(f.range.hi * 2 + 1);
      EXPECT_THROW(parseFieldText(f, bad), InputError) << f.flag;
      std::string pointer = "/" + f.key();
      std::replace(pointer.begin(), pointer.end(), '.', '/');
      nlohmann::json render;
      render[nlohmann::json::json_pointer(pointer)] = f.range.hi * 2 + 1;
      EXPECT_THROW(renderSettingsFromJson(render, "s.json", {}), InputError) << f.name;
    }
  }
  EXPECT_THROW(parseFieldText(*findField("render.crop"), "5,2,0,1,0,1"), InputError);
  EXPECT_THROW(parseFieldText(*findField("render.jitter"), "yes"), InputError);
  EXPECT_THROW(parseFieldText(*findField("render.mode"), "volume"), InputError);
}

}  // namespace
}  // namespace tfs
