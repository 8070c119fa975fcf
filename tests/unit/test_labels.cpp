// Label maps and tables (docs/contract.md §4, §9): both table formats and their errors, the grid
// check, the nearest voxel and its boundary, the mask rule, and labels in scenes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "renderer/core/error.h"
#include "renderer/formats/labels/label_io.h"
#include "renderer/formats/scene/scene_io.h"
#include "renderer/volume/labels.h"
#include "renderer/volume/synthetic.h"
#include "test_support.h"

namespace tfs {
namespace {

namespace fs = std::filesystem;

/// The message of the InputError `f` throws ("" when it throws none).
template <typename F>
std::string errorOf(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

Volume idVolume(std::array<int, 3> dims, VoxelType type, const std::vector<double>& values) {
  Volume v;
  v.dims = dims;
  v.type = type;
  v.source = "seg.nrrd";
  v.data.resize(v.voxelCount() * voxelSize(type));
  for (std::size_t i = 0; i < v.voxelCount(); ++i) {
    const double x = values[i % values.size()];
    if (type == VoxelType::UInt8) {
      v.data[i] = static_cast<std::uint8_t>(x);
    } else if (type == VoxelType::UInt16) {
      const auto u = static_cast<std::uint16_t>(x);
      std::memcpy(v.data.data() + i * 2, &u, 2);
    } else if (type == VoxelType::Float32) {
      const auto f = static_cast<float>(x);
      std::memcpy(v.data.data() + i * 4, &f, 4);
    }
  }
  return v;
}

Volume intensity(std::array<int, 3> dims) {
  Volume v;
  v.dims = dims;
  v.type = VoxelType::UInt8;
  v.source = "ct.nrrd";
  v.data.assign(v.voxelCount(), 0);
  return v;
}

}  // namespace

TEST(LabelTables, SlicerColourTable) {
  const LabelTable t = parseLabelTable(
      "# Color table file /tmp/x.ctbl\n# 3 values\n0 Background 0 0 0 0\n"
      "1 bone 241 214 145 255\n  7 vessel 216 101 79 128\n\n12 hidden_thing 10 20 30 0\n",
      "t.ctbl");
  ASSERT_EQ(t.entries.size(), 4u);
  EXPECT_FALSE(t.entries.at(0).visible);
  EXPECT_EQ(t.entries.at(1).name, "bone");
  EXPECT_NEAR(t.entries.at(1).colour->r, 241.0 / 255.0, 1e-12);
  EXPECT_DOUBLE_EQ(t.entries.at(1).opacity, 1.0);
  EXPECT_NEAR(t.entries.at(7).opacity, 128.0 / 255.0, 1e-12);  // A/255 is m
  EXPECT_TRUE(t.entries.at(7).visible);
  EXPECT_FALSE(t.entries.at(12).visible);  // A = 0 hides
  EXPECT_EQ(labelLookup(t, 12).a, 0.0f);
  EXPECT_EQ(labelLookup(t, 99).a, 0.0f);  // not in the table: hidden
}

TEST(LabelTables, ItkSnapLabelFile) {
  const LabelTable t = parseLabelTable(
      "################################################\n"
      "# ITK-SnAP Label Description File\n"
      "# IDX   -R-  -G-  -B-  -A--  VIS MSH  LABEL\n"
      "    0     0    0    0        0  0  0    \"Clear Label\"\n"
      "    1   255    0    0        1  1  1    \"Left ventricle\"\n"
      "    2     0  255    0      0.5  1  1    \"Right ventricle\"\n"
      "    3     0    0  255        1  0  1    \"Off\"\n",
      "seg.label");
  ASSERT_EQ(t.entries.size(), 4u);
  EXPECT_EQ(t.entries.at(1).name, "Left ventricle");  // names keep their spaces
  EXPECT_EQ(*t.entries.at(1).colour, glm::dvec3(1.0, 0.0, 0.0));
  EXPECT_DOUBLE_EQ(t.entries.at(2).opacity, 0.5);
  EXPECT_FALSE(t.entries.at(3).visible);
  EXPECT_FALSE(t.entries.at(0).visible);
}

TEST(LabelTables, BadTablesNameTheFileAndLine) {
  EXPECT_EQ(errorOf([] { parseLabelTable("1 bone 241 214\n", "a.ctbl"); }),
            "a.ctbl: line 1: expected id name R G B A (3D Slicer's colour table), got 4 fields");
  EXPECT_NE(errorOf([] {
              parseLabelTable("# c\n1 bone 241 214 300 255\n", "a.ctbl");
            }).find("a.ctbl: line 2: colour"),
            std::string::npos);
  EXPECT_NE(errorOf([] {
              parseLabelTable("1 a 1 2 3 255\n1 b 1 2 3 255\n", "a.ctbl");
            }).find("a.ctbl: line 2: label 1 is listed twice"),
            std::string::npos);
  EXPECT_NE(errorOf([] { parseLabelTable("70000 a 1 2 3 255\n", "a.ctbl"); }).find("label id"),
            std::string::npos);
  EXPECT_NE(errorOf([] {
              parseLabelTable("1 0 0 0 1.5 1 1 \"x\"\n", "s.label");
            }).find("s.label: line 1: opacity"),
            std::string::npos);
  EXPECT_NE(errorOf([] { parseLabelTable("# only comments\n", "e.ctbl"); }).find("no labels"),
            std::string::npos);
  EXPECT_NE(errorOf([] { parseLabelTable(std::string("1 a\0 1 2 3", 10), "n.ctbl"); }).find("NUL"),
            std::string::npos);
  EXPECT_NE(errorOf([] { loadLabelTable("/nonexistent/t.ctbl"); }).find("/nonexistent/t.ctbl"),
            std::string::npos);
}

TEST(LabelTables, SlicerTextAndJsonRoundTrip) {
  LabelTable t;
  t.entries[0] = {"Background", glm::dvec3(0.0), 0.0, false};
  t.entries[3] = {"two words", glm::dvec3(1.0, 0.5, 0.0), 1.0, true};
  t.entries[9] = {"faint", glm::dvec3(0.2, 0.4, 0.6), 0.2, true};
  const LabelTable back = parseLabelTable(labelTableToSlicer(t), "x.ctbl");
  EXPECT_EQ(back.entries.at(3).name, "two_words");
  EXPECT_NEAR(back.entries.at(9).opacity, 51.0 / 255.0, 1e-12);
  EXPECT_FALSE(back.entries.at(0).visible);
  const LabelTable json = labelTableFromJson(labelTableToJson(t), "scene");
  EXPECT_EQ(json, t);
  EXPECT_NE(errorOf([] {
              labelTableFromJson(nlohmann::json::parse(R"({"labels": [{"id": 1, "opacity": 2}]})"),
                                 "s.json: volume.labels.table");
            }),
            "");
  EXPECT_NE(errorOf([] {
              labelTableFromJson(nlohmann::json::parse(R"({"labels": [{"id": -1}]})"), "s.json");
            }).find("s.json.labels[0].id"),
            std::string::npos);
}

TEST(LabelMaps, IdsAreCheckedAndCounted) {
  const Volume ct = intensity({4, 3, 2});
  const LabelMap m = labelMapFromVolume(idVolume({4, 3, 2}, VoxelType::UInt16, {0, 5, 300}), ct);
  EXPECT_EQ(m.present, (std::vector<int>{0, 5, 300}));
  EXPECT_EQ(m.maxId(), 300);
  EXPECT_EQ(m.at(1, 0, 0), 5);
  // Floats that are whole numbers are ids; others, and negatives, are refused.
  EXPECT_NO_THROW(labelMapFromVolume(idVolume({4, 3, 2}, VoxelType::Float32, {0, 2}), ct));
  EXPECT_NE(errorOf([&] {
              labelMapFromVolume(idVolume({4, 3, 2}, VoxelType::Float32, {0, 2.5}), ct);
            }).find("seg.nrrd: voxel (1, 0, 0) holds 2.5"),
            std::string::npos);
  Volume negative = idVolume({4, 3, 2}, VoxelType::UInt8, {1});
  negative.intercept = -5;
  EXPECT_NE(errorOf([&] { labelMapFromVolume(negative, ct); }).find("holds -4"), std::string::npos);
}

TEST(LabelMaps, AGridMismatchIsRefused) {
  const Volume ct = intensity({4, 3, 2});
  EXPECT_EQ(errorOf([&] {
              labelMapFromVolume(idVolume({4, 3, 3}, VoxelType::UInt8, {1}), ct);
            }),
            "seg.nrrd: the label map is 4x3x3 voxels but the volume ct.nrrd is 4x3x2: a label map "
            "must lie on the volume's grid");
  Volume spaced = idVolume({4, 3, 2}, VoxelType::UInt8, {1});
  spaced.spacing = {1.0, 1.0, 1.5};
  EXPECT_NE(errorOf([&] { labelMapFromVolume(spaced, ct); }).find("the spacings differ"),
            std::string::npos);
  // Both oriented: the corners must agree within 1e-3 mm.
  Volume a = ct;
  a.oriented = true;
  a.origin = {10.0, 20.0, 30.0};
  Volume b = idVolume({4, 3, 2}, VoxelType::UInt8, {1});
  b.oriented = true;
  b.origin = a.origin + glm::dvec3(0.0, 0.0, 0.0005);
  EXPECT_NO_THROW(labelMapFromVolume(b, a));
  b.origin = a.origin + glm::dvec3(0.0, 0.0, 0.01);
  EXPECT_NE(errorOf([&] { labelMapFromVolume(b, a); }).find("differ by up to 0.01 mm"),
            std::string::npos);
  b.origin = a.origin;
  b.directions = glm::dmat3(-1, 0, 0, 0, 1, 0, 0, 0, 1);  // flipped along x
  EXPECT_NE(errorOf([&] { labelMapFromVolume(b, a); }).find("differ by up to 6 mm"),
            std::string::npos);
  // A map without orientation takes the oriented volume's grid, and says so.
  const LabelMap m = labelMapFromVolume(idVolume({4, 3, 2}, VoxelType::UInt8, {1}), a);
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_NE(m.warnings[0].find("no orientation"), std::string::npos);
}

TEST(LabelMaps, TheNearestVoxelsBoundaryLiesHalfwayBetweenCentres) {
  const Volume ct = intensity({4, 1, 1});
  const LabelMap m = labelMapFromVolume(idVolume({4, 1, 1}, VoxelType::UInt8, {1, 2, 3, 4}), ct);
  // Voxel centres at (i + 0.5) / 4; the boundary between voxels 1 and 2 at tc = 0.5.
  EXPECT_EQ(labelAt(m, {0.4999, 0.5, 0.5}), 2);
  EXPECT_EQ(labelAt(m, {0.5001, 0.5, 0.5}), 3);
  EXPECT_EQ(labelAt(m, {0.375, 0.5, 0.5}), 2);  // a centre
  EXPECT_EQ(labelAt(m, {-0.2, 0.5, 0.5}), 1);   // clamped to the edge
  EXPECT_EQ(labelAt(m, {1.2, 0.5, 0.5}), 4);
}

TEST(LabelMaps, DistinctColoursFillWhatTheTableLacks) {
  const Volume ct = intensity({5, 1, 1});
  const LabelMap m = labelMapFromVolume(idVolume({5, 1, 1}, VoxelType::UInt8, {0, 1, 2, 3, 4}), ct);
  LabelTable given;
  given.entries[2] = {"kept", glm::dvec3(0.1), 0.5, true};
  const LabelTable t = completeLabelTable(given, m);
  EXPECT_EQ(t.entries.size(), 5u);
  EXPECT_FALSE(t.entries.at(0).visible);
  EXPECT_EQ(t.entries.at(2).name, "kept");
  for (int a = 1; a <= 4; ++a) {
    for (int b = a + 1; b <= 4; ++b) {
      if (a == 2 || b == 2) {
        continue;
      }
      EXPECT_GT(glm::length(*t.entries.at(a).colour - *t.entries.at(b).colour), 0.15)
          << a << " vs " << b;
    }
  }
}

TEST(LabelMaps, TheMaskScalesTheReferenceStepsOpacity) {
  // α_TF = 0.3 at the reference step, step ratio 0.4: Ã = 1 − 0.7^0.4; with m = 0.5 the corrected
  // opacity is 1 − (1 − 0.15)^0.4, the label's colour associated with it.
  const double r = 0.4;
  const double tilde = 1.0 - std::pow(0.7, r);
  const glm::dvec4 e(0.9 * tilde, 0.6 * tilde, 0.3 * tilde, tilde);
  const glm::dvec4 got = applyLabel(e, {0.2f, 0.4f, 0.8f, 0.5f}, r, true);
  const double want = 1.0 - std::pow(0.85, r);
  EXPECT_NEAR(got.a, want, 1e-12);
  EXPECT_NEAR(got.b, static_cast<double>(0.8f) * want, 1e-12);
  // No colour: the TF's Ĉ with the new opacity; non-associated: Ĉ itself.
  const glm::dvec4 tfColour = applyLabel(e, {-1.0f, -1.0f, -1.0f, 0.5f}, r, true);
  EXPECT_NEAR(tfColour.r, 0.9 * want, 1e-12);
  const glm::dvec4 plain(0.9, 0.6, 0.3, tilde);
  EXPECT_NEAR(applyLabel(plain, {-1.0f, -1.0f, -1.0f, 0.5f}, r, false).r, 0.9, 1e-12);
  // m = 1 without a colour is e; hidden is 0.
  EXPECT_EQ(applyLabel(e, {-1.0f, -1.0f, -1.0f, 1.0f}, r, true), e);
  EXPECT_EQ(applyLabel(e, {1.0f, 0.0f, 0.0f, 0.0f}, r, true), glm::dvec4(0.0));
}

TEST(LabelMaps, ScenesCarryTheLabels) {
  const fs::path dir = test::scratchDir();
  Scene scene;
  scene.volume.path = "ct.nrrd";
  SceneLabels l;
  l.path = "seg.nrrd";
  l.table = LabelTable{};
  l.table->entries[4] = {"tumour", glm::dvec3(1.0, 0.0, 0.0), 0.7, true};
  l.mode = LabelMode::Off;
  scene.volume.labels = l;
  saveScene(scene, (dir / "a.scene.json").string());
  const Scene back = loadScene((dir / "a.scene.json").string());
  ASSERT_TRUE(back.volume.labels);
  EXPECT_EQ(back.volume.labels->path, "seg.nrrd");
  EXPECT_EQ(back.volume.labels->mode, LabelMode::Off);
  ASSERT_TRUE(back.volume.labels->table);
  EXPECT_EQ(*back.volume.labels->table, *l.table);
  // A table may be a path; a bad mode names the JSON path.
  nlohmann::json doc = sceneToJson(scene);
  doc["volume"]["labels"]["table"] = "seg.ctbl";
  EXPECT_EQ(sceneFromJson(doc, "s.json").volume.labels->tablePath, "seg.ctbl");
  doc["volume"]["labels"]["mode"] = "blend";
  EXPECT_EQ(errorOf([&] { sceneFromJson(doc, "s.json"); }),
            "s.json: volume.labels.mode: expected \"mask\" or \"off\", got \"blend\"");
  doc["volume"]["labels"].erase("path");
  EXPECT_NE(errorOf([&] { sceneFromJson(doc, "s.json"); }).find("volume.labels.path: missing"),
            std::string::npos);
}

}  // namespace tfs
