// The field tables: every setting once, and every reader and writer that walks them keeps it.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "app/render_options.h"
#include "renderer/core/error.h"
#include "renderer/core/setting_ranges.h"
#include "renderer/formats/scene/scene_io.h"
#include "renderer/render/classification.h"
#include "renderer/render/setting_fields.h"
#include "renderer/render/shader_variant.h"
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
  EXPECT_EQ(sizeof(RenderSettings), 248u) << "RenderSettings changed: is each member a field?";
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

namespace tfs {
namespace {

/// What the caster makes of `s`: the shader variant and the table's bake (its step and reference
/// step only where opacity correction uses them).
struct Effect {
  std::uint32_t key = 0;
  bool preIntegrated = false;
  BakeSettings bake;
  bool operator==(const Effect& o) const {
    return key == o.key && preIntegrated == o.preIntegrated &&
           bake.associated == o.bake.associated &&
           bake.opacityCorrection == o.bake.opacityCorrection &&
           (!bake.opacityCorrection ||
            (bake.step == o.bake.step && bake.referenceStep == o.bake.referenceStep));
  }
};

Effect effectOf(const RenderSettings& s) {
  const TransferFunction tf = TransferFunction::defaultRamp(0.0, 1.0);
  return {shaderKey(shaderInputsFor(s)), preIntegrated(s), tableBakeSettings(tf, s)};
}

struct Flip {
  const char* name;
  void (*apply)(RenderSettings&);
  bool throughTheKey;  ///< its effect shows in the variant or the bake (not only in a uniform)
};

// The panel greys a field and the CLI notes it when inactiveReason() says it does nothing: hold
// that to the caster, in MIP, back-to-front, pre-integrated and the other modes that leave
// settings idle. A field marked idle must change neither the variant nor the bake; a switch not
// marked must change one of them.
TEST(SettingFields, ASettingMarkedIdleChangesNothingAndOneNotMarkedDoes) {
  const Flip flips[] = {
      {"render.compositing",
       [](RenderSettings& s) {
         s.compositing = s.compositing == Compositing::FrontToBack ? Compositing::BackToFront
                                                                   : Compositing::FrontToBack;
       },
       true},
      {"render.earlyTermination",
       [](RenderSettings& s) { s.earlyTermination = !s.earlyTermination; }, true},
      {"render.ertThreshold", [](RenderSettings& s) { s.ertThreshold = 1.0; }, true},
      {"render.opacityCorrection",
       [](RenderSettings& s) { s.opacityCorrection = !s.opacityCorrection; }, true},
      {"render.referenceStep", [](RenderSettings& s) { s.referenceStep = 2.5; }, true},
      {"render.associated", [](RenderSettings& s) { s.associated = !s.associated; }, true},
      {"render.emptySpaceSkipping",
       [](RenderSettings& s) { s.emptySpaceSkipping = !s.emptySpaceSkipping; }, true},
      {"render.classification",
       [](RenderSettings& s) {
         s.classification = s.classification == Classification::Post ? Classification::PreIntegrated
                                                                     : Classification::Post;
       },
       true},
      {"render.jitter", [](RenderSettings& s) { s.jitter = !s.jitter; }, true},
      {"render.shading.enabled", [](RenderSettings& s) { s.shading.enabled = !s.shading.enabled; },
       true},
      {"render.shading.ambient", [](RenderSettings& s) { s.shading.ambient = 0.77; }, false},
      {"render.shadows.enabled", [](RenderSettings& s) { s.shadows.enabled = !s.shadows.enabled; },
       true},
      {"render.shadows.ambient", [](RenderSettings& s) { s.shadows.ambient = 0.61; }, false},
      {"render.shading.specular", [](RenderSettings& s) { s.shading.specular = 0.11; }, false},
  };
  struct Mode {
    const char* what;
    void (*apply)(RenderSettings&);
  };
  const Mode modes[] = {
      {"default", [](RenderSettings&) {}},
      {"MIP", [](RenderSettings& s) { s.mode = RenderMode::MaximumIntensity; }},
      {"MIP, shaded",
       [](RenderSettings& s) {
         s.mode = RenderMode::MaximumIntensity;
         s.shading.enabled = true;
       }},
      {"back-to-front", [](RenderSettings& s) { s.compositing = Compositing::BackToFront; }},
      {"non-associated", [](RenderSettings& s) { s.associated = false; }},
      {"pre-integrated",
       [](RenderSettings& s) { s.classification = Classification::PreIntegrated; }},
      {"shaded", [](RenderSettings& s) { s.shading.enabled = true; }},
      {"no termination", [](RenderSettings& s) { s.earlyTermination = false; }},
      {"no correction", [](RenderSettings& s) { s.opacityCorrection = false; }},
  };
  int marked = 0;
  for (const Mode& m : modes) {
    RenderSettings base;
    m.apply(base);
    for (const Flip& f : flips) {
      RenderSettings flipped = base;
      f.apply(flipped);
      const bool same = effectOf(base) == effectOf(flipped);
      const char* why = inactiveReason(base, f.name);
      if (why != nullptr) {
        ++marked;
        EXPECT_TRUE(same) << m.what << ": " << f.name << " is marked idle (" << why
                          << ") but changes the render";
      } else if (f.throughTheKey) {
        EXPECT_FALSE(same) << m.what << ": " << f.name
                           << " changes nothing here: inactiveReason() should say why";
      }
    }
  }
  EXPECT_GE(marked, 12) << "MIP alone leaves eight fields idle";
  EXPECT_EQ(inactiveReason(RenderSettings{}, "render.step"), nullptr) << "the step always matters";
}

/// The default of field `f` as the guide writes it in brackets: a switch's on/off, a choice's
/// name, a number in %g; "" for a list or an optional field (the guide words those).
template <typename T>
std::string defaultText(const Field<T>& f) {
  const FieldValue v = f.get(T{});
  if (const bool* b = std::get_if<bool>(&v)) {
    return f.names.size() == 2 ? f.names[*b ? 1 : 0] : (*b ? "on" : "off");
  }
  if (const std::string* name = std::get_if<std::string>(&v)) {
    return *name;
  }
  if (const double* d = std::get_if<double>(&v)) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", *d);
    return text;
  }
  return "";
}

/// Every flag of the field tables has its row in docs/guide.md's option tables, and where the
/// row gives a default in brackets right after the flag, it is the table's: the guide cannot
/// drift from the code.
template <typename T>
void expectInTheGuide(std::span<const Field<T>> fields, const std::string& guide, int& checked) {
  for (const auto& f : fields) {
    if (*f.flag == '\0') {
      continue;
    }
    const std::string flag = f.flag;
    EXPECT_NE(guide.find("`" + flag), std::string::npos) << flag << " has no row in docs/guide.md";
    const std::regex bracket("`" + flag + "( [^`]*)?` \\[([^\\]]*)\\]");
    std::smatch m;
    const std::string want = defaultText(f);
    if (!want.empty() && std::regex_search(guide, m, bracket)) {
      const std::string said = m[2].str();
      // "[the preset's, else off]" words a default the preset may set; the rest is the value.
      if (said.find("preset") == std::string::npos) {
        EXPECT_EQ(said, want) << flag << ": docs/guide.md says [" << said << "]";
        ++checked;
      }
    }
  }
}

TEST(SettingFields, TheGuideListsEveryFlagWithItsDefault) {
  std::ifstream in(std::string(TFS_SOURCE_DIR) + "/docs/guide.md");
  ASSERT_TRUE(in) << "docs/guide.md";
  std::stringstream text;
  text << in.rdbuf();
  const std::string guide = text.str();
  int checked = 0;
  expectInTheGuide(renderFields(), guide, checked);
  expectInTheGuide(cameraFields(), guide, checked);
  EXPECT_GE(checked, 15) << "defaults compared";
}

}  // namespace
}  // namespace tfs
