// Time series (docs/contract.md §13): which sources are series and in what order, the checks of
// their steps, the range over the series, the volume at a time between steps, the scene's
// volume.time, and the step cache's budget.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "renderer/core/byte_lru.h"
#include "renderer/core/error.h"
#include "renderer/core/text_util.h"
#include "renderer/formats/scene/animation.h"
#include "renderer/formats/scene/scene_io.h"
#include "renderer/formats/volume/step_cache.h"
#include "renderer/formats/volume/time_series.h"
#include "renderer/render/empty_space.h"
#include "renderer/volume/synthetic.h"
#include "tests/support/dicom_writer.h"

namespace tfs {
namespace {

namespace fs = std::filesystem;

/// A raw NRRD of `steps` 4x3x2 uint16 steps; step t's voxel i holds 100 t + i.
void writeNrrd(const fs::path& path, int steps, const std::string& kinds, int nz = 2) {
  std::ofstream f(path, std::ios::binary);
  f << "NRRD0004\ntype: ushort\ndimension: " << (steps > 1 ? 4 : 3) << "\nsizes: 4 3 " << nz;
  if (steps > 1) {
    f << " " << steps;
  }
  f << "\nencoding: raw\nendian: little\n";
  if (!kinds.empty()) {
    f << "kinds: " << kinds << "\n";
  }
  f << "\n";
  for (int t = 0; t < steps; ++t) {
    for (int i = 0; i < 4 * 3 * nz; ++i) {
      const auto v = static_cast<std::uint16_t>(100 * t + i);
      f.write(reinterpret_cast<const char*>(&v), 2);
    }
  }
}

class TimeSeriesFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("tfs-series-" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST(NaturalOrder, NumbersCompareAsNumbers) {
  EXPECT_TRUE(detail::naturalLess("s2.nrrd", "s10.nrrd"));
  EXPECT_FALSE(detail::naturalLess("s10.nrrd", "s2.nrrd"));
  EXPECT_TRUE(detail::naturalLess("a.nrrd", "b.nrrd"));
  EXPECT_TRUE(detail::naturalLess("t9_x", "t10_a"));
}

TEST_F(TimeSeriesFiles, AFolderOfVolumesIsASeriesInNaturalOrder) {
  for (int t : {0, 1, 2, 10}) {
    writeNrrd(dir_ / ("s" + std::to_string(t) + ".nrrd"), 1, "");
    // Each file's voxel 0 says which it is: rewrite it as 7 t.
    std::fstream f(dir_ / ("s" + std::to_string(t) + ".nrrd"),
                   std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(-24 * 2, std::ios::end);
    const auto v = static_cast<std::uint16_t>(7 * t);
    f.write(reinterpret_cast<const char*>(&v), 2);
  }
  const auto files = volumeSeriesFiles(dir_.string());
  ASSERT_EQ(files.size(), 4u);
  EXPECT_EQ(fs::path(files[3]).filename(), "s10.nrrd");
  const auto series = openTimeSeries(dir_.string());
  ASSERT_EQ(series->steps(), 4);
  EXPECT_DOUBLE_EQ(series->step(2).stored(0, 0, 0), 14.0);
  EXPECT_DOUBLE_EQ(series->step(3).stored(0, 0, 0), 70.0);
  // The glob matches the same steps.
  EXPECT_EQ(openTimeSeries((dir_ / "s*.nrrd").string())->steps(), 4);
  // loadVolume of the folder is step 0, and says so.
  const Volume first = loadVolume(dir_.string());
  ASSERT_FALSE(first.warnings.empty());
  EXPECT_NE(first.warnings.back().find("a time series of 4 volumes"), std::string::npos);
}

TEST_F(TimeSeriesFiles, A4dNrrdReadsEachStepAtItsOffset) {
  writeNrrd(dir_ / "4d.nrrd", 5, "domain domain domain time");
  const auto series = openTimeSeries((dir_ / "4d.nrrd").string());
  ASSERT_EQ(series->steps(), 5);
  const Volume s3 = series->step(3);
  EXPECT_EQ(s3.dims, (std::array<int, 3>{4, 3, 2}));
  EXPECT_DOUBLE_EQ(s3.stored(1, 0, 0), 301.0);
  EXPECT_DOUBLE_EQ(s3.stored(3, 2, 1), 323.0);
  // Every step carries the series' range, so that one TF classifies each alike.
  EXPECT_EQ(s3.range, (std::array<double, 2>{0.0, 423.0}));
  EXPECT_EQ(series->step(0).range, s3.range);
  EXPECT_EQ(series->rangeNote(), "over all 5 steps");
  // A list axis after three space axes is time too; channels first stay channels.
  writeNrrd(dir_ / "list.nrrd", 3, "domain domain domain list");
  EXPECT_EQ(openTimeSeries((dir_ / "list.nrrd").string())->steps(), 3);
  EXPECT_THROW(series->step(5), InputError);
  EXPECT_THROW(series->step(-1), InputError);
}

TEST_F(TimeSeriesFiles, AStepOnAnotherGridIsRefusedNamingIt) {
  writeNrrd(dir_ / "a0.nrrd", 1, "");
  writeNrrd(dir_ / "a1.nrrd", 1, "", 3);
  try {
    const auto series = openTimeSeries(dir_.string());
    FAIL() << "a series on two grids opened";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("a1.nrrd: 4x3x3 voxels; step 0 has 4x3x2"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(TimeSeriesFiles, DicomTemporalPositionsAreSteps) {
  // Two temporal positions of three slices each, written in no particular order; step t's
  // pixels hold 10 t + z.
  for (int t : {1, 0}) {
    for (int z : {2, 0, 1}) {
      test::DicomSliceSpec spec;
      spec.position = {0.0, 0.0, 2.0 * z};
      spec.temporal = std::to_string(t + 1);
      ASSERT_TRUE(test::writeDicomSlice(dir_ / ("im" + std::to_string(7 * t + z) + ".dcm"), spec,
                                        std::string(64, static_cast<char>(10 * t + z))));
    }
  }
  const auto series = openTimeSeries(dir_.string());
  ASSERT_EQ(series->steps(), 2);
  EXPECT_EQ(series->kind(), "DICOM temporal positions");
  const Volume s1 = series->step(1);
  EXPECT_EQ(s1.dims, (std::array<int, 3>{8, 8, 3}));
  EXPECT_DOUBLE_EQ(s1.stored(3, 3, 0), 10.0);
  EXPECT_DOUBLE_EQ(s1.stored(3, 3, 2), 12.0);
  EXPECT_DOUBLE_EQ(series->step(0).stored(3, 3, 1), 1.0);
  const Volume first = loadVolume(dir_.string());
  EXPECT_DOUBLE_EQ(first.stored(3, 3, 2), 2.0);
  ASSERT_FALSE(first.warnings.empty());
  EXPECT_NE(first.warnings.back().find("2 temporal positions"), std::string::npos);
}

TEST_F(TimeSeriesFiles, ADicomTimePerSliceIsOneVolume) {
  for (int z = 0; z < 3; ++z) {
    test::DicomSliceSpec spec;
    spec.position = {0.0, 0.0, 1.0 * z};
    spec.temporal = std::to_string(z);  // every slice its own time point: not a series
    ASSERT_TRUE(test::writeDicomSlice(dir_ / ("s" + std::to_string(z) + ".dcm"), spec,
                                      std::string(64, static_cast<char>(z))));
  }
  const OpenedVolume o = openVolume(dir_.string());
  EXPECT_FALSE(o.series);
  EXPECT_EQ(o.first.dims[2], 3);
}

TEST(TimeSeries, TheTimeIsCheckedAndRoundsHalvesUp) {
  const auto series = openTimeSeries("synthetic:beating:12:6");
  EXPECT_EQ(series->steps(), 6);
  EXPECT_THROW(checkTime(6.0, 6, "--time"), InputError);
  EXPECT_THROW(checkTime(-0.5, 6, "--time"), InputError);
  EXPECT_THROW(checkTime(std::nan(""), 6, "--time"), InputError);
  const Volume half = volumeAtTime(*series, 2.5, TimeInterpolation::Nearest, "--time");
  const Volume three = series->step(3);
  EXPECT_EQ(half.data, three.data);
  const Volume near = volumeAtTime(*series, 2.49, TimeInterpolation::Nearest, "--time");
  EXPECT_EQ(near.data, series->step(2).data);
}

TEST(TimeSeries, LinearBlendsTheDataValuesOfTheTwoSteps) {
  const auto series = openTimeSeries("synthetic:beating:16:8");
  const Volume a = series->step(2);
  const Volume b = series->step(3);
  const Volume v = volumeAtTime(*series, 2.25, TimeInterpolation::Linear, "--time");
  ASSERT_EQ(v.type, VoxelType::Float32);
  EXPECT_EQ(v.range, a.range);
  for (int z = 0; z < 16; z += 3) {
    for (int y = 0; y < 16; y += 2) {
      for (int x = 0; x < 16; ++x) {
        const double want = 0.75 * a.value(x, y, z) + 0.25 * b.value(x, y, z);
        EXPECT_EQ(v.value(x, y, z), static_cast<double>(static_cast<float>(want)));
      }
    }
  }
  // An integer time is the step itself, at its own voxel type.
  const Volume whole = volumeAtTime(*series, 3.0, TimeInterpolation::Linear, "--time");
  EXPECT_EQ(whole.type, VoxelType::UInt16);
  EXPECT_EQ(whole.data, b.data);
}

TEST(TimeSeries, SceneTimeRoundTripsAndKeyframesBlendIt) {
  nlohmann::json doc = {
      {"format", "tfstudio.scene"},
      {"version", 1},
      {"volume", {{"path", "x.nrrd"}, {"time", 2.5}, {"timeInterpolation", "linear"}}}};
  const Scene s = sceneFromJson(doc, "t.json");
  ASSERT_TRUE(s.volume.time);
  EXPECT_DOUBLE_EQ(*s.volume.time, 2.5);
  EXPECT_EQ(s.volume.timeInterpolation, TimeInterpolation::Linear);
  const Scene back = sceneFromJson(sceneToJson(s), "t.json");
  EXPECT_DOUBLE_EQ(*back.volume.time, 2.5);
  Scene later = s;
  later.volume.time = 6.5;
  EXPECT_DOUBLE_EQ(*blendScenes(s, later, 0.25, 0.0, 1.0).volume.time, 3.5);
  doc["volume"]["timeInterpolation"] = "cubic";
  EXPECT_THROW(sceneFromJson(doc, "t.json"), InputError);
  doc["volume"]["timeInterpolation"] = "nearest";
  doc["volume"]["time"] = -1;
  EXPECT_THROW(sceneFromJson(doc, "t.json"), InputError);
}

TEST(ValueBlockRanges, EqualTheFullRangesValues) {
  for (const std::string spec :
       {"synthetic:beating:37:4", "synthetic:sphere:20", "synthetic:marschner-lobb:17"}) {
    Volume v = loadVolume(spec);
    if (v.type == VoxelType::Float32) {
      reinterpret_cast<float*>(v.data.data())[5] = std::nanf("");  // NaN occupies nothing
    }
    const BlockRanges full = computeBlockRanges(v);
    const BlockRanges fast = computeValueBlockRanges(v);
    EXPECT_EQ(fast.blocks, full.blocks) << spec;
    EXPECT_EQ(fast.min, full.min) << spec;
    EXPECT_EQ(fast.max, full.max) << spec;
    EXPECT_TRUE(fast.gradMax.empty());
  }
}

TEST(ByteLru, DropsTheLeastRecentlyUsedButWhatItKeeps) {
  ByteLru<int, int> lru(30);
  lru.insert(1, std::make_shared<const int>(1), 10);
  lru.insert(2, std::make_shared<const int>(2), 10);
  lru.insert(3, std::make_shared<const int>(3), 10);
  ASSERT_TRUE(lru.find(1));  // 1 is now the most recent: 2 goes next
  lru.insert(4, std::make_shared<const int>(4), 10);
  EXPECT_FALSE(lru.contains(2));
  EXPECT_TRUE(lru.contains(1));
  lru.insert(5, std::make_shared<const int>(5), 10, [](const int& k) { return k == 3; });
  EXPECT_TRUE(lru.contains(3));  // kept, though the oldest
  EXPECT_FALSE(lru.contains(1));
  EXPECT_EQ(lru.bytes(), 30u);
  EXPECT_EQ(lru.peak(), 30u);  // what it held after each insert
}

TEST(StepCache, PlaysAWholeSeriesWithinItsBudget) {
  const auto series = openTimeSeries("synthetic:beating:24:10");
  const std::size_t step = series->stepBytes();
  StepCache cache(series, 3 * step);
  EXPECT_EQ(cache.capacity(), 3);
  for (int t = 0; t < 10; ++t) {
    const auto v = cache.wait(t, 10000);
    ASSERT_TRUE(v) << "step " << t;
    EXPECT_EQ(v->data, series->step(t).data);
  }
  const StepCacheStats s = cache.stats();
  EXPECT_LE(s.hostPeak, 3 * step);
  EXPECT_LE(s.resident, 3);
  EXPECT_GE(s.decoded, 10u);
  EXPECT_TRUE(cache.takeErrors().empty());
}

}  // namespace
}  // namespace tfs
