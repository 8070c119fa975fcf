// OME-Zarr (docs/contract.md §12): stores written by Python's zarr (every compressor, dtype, byte
// order, order F, nested keys, missing chunks, NGFF channels, units and time) read exactly; the
// pyramid `tfstudio convert` writes checked by Python's zarr; hostile metadata and chunks refused
// or read as the fill value, naming the file and the field.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "renderer/core/error.h"
#include "renderer/formats/volume/io_util.h"
#include "renderer/formats/volume/volume_loader.h"
#include "renderer/formats/volume/zarr.h"
#include "renderer/formats/volume/zarr_write.h"
#include "test_support.h"

namespace tfs {
namespace {
namespace fs = std::filesystem;
using test::expectContains;
using test::messageOf;

/// The stores of tests/support/write_zarr_stores.py, written once for the suite.
class OmeZarrPython : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // One folder per process: ctest runs each test of the suite in a process of its own, side by
    // side.
    dir_ = fs::path(TFS_TEST_OUTPUT_DIR) / "unit" / ("zarr-stores-" + std::to_string(getpid()));
    fs::remove_all(dir_);
    const std::string cmd = std::string("/usr/bin/python3 '") + TFS_SOURCE_DIR +
                            "/tests/support/write_zarr_stores.py' '" + dir_.string() +
                            "' > /dev/null 2>&1";
    written_ = std::system(cmd.c_str()) == 0;
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  void SetUp() override {
    if (!written_) {
      GTEST_SKIP() << "python3-zarr is not installed (scripts/setup installs it for tests)";
    }
  }
  static fs::path dir_;
  static bool written_;
};
fs::path OmeZarrPython::dir_;
bool OmeZarrPython::written_ = false;

/// Every voxel of `v` equals the .npy's (what Python wrote beside the store).
void expectSameValues(const Volume& v, const fs::path& npy) {
  const Volume want = loadVolume(npy.string());
  ASSERT_EQ(v.dims, want.dims) << npy;
  int bad = 0;
  for (int z = 0; z < v.dims[2]; ++z) {
    for (int y = 0; y < v.dims[1]; ++y) {
      for (int x = 0; x < v.dims[0]; ++x) {
        if (v.value(x, y, z) != want.value(x, y, z) && bad++ < 3) {
          ADD_FAILURE() << npy << " at " << x << "," << y << "," << z << ": " << v.value(x, y, z)
                        << " != " << want.value(x, y, z);
        }
      }
    }
  }
  EXPECT_EQ(bad, 0) << npy;
}

TEST_F(OmeZarrPython, EveryCompressorReadsExactly) {
  for (const char* name : {"blosc-lz4", "blosc-lz4hc", "blosc-blosclz", "blosc-zstd", "blosc-zlib",
                           "blosc-bitshuffle", "zlib", "gzip", "zstd", "none"}) {
    SCOPED_TRACE(name);
    const Volume v = loadVolume((dir_ / name).string());
    EXPECT_EQ(v.type, VoxelType::UInt16);
    expectSameValues(v, dir_ / (std::string(name) + ".expected.npy"));
  }
}

TEST_F(OmeZarrPython, EveryDtypeAndByteOrderReadsExactly) {
  const std::pair<const char*, VoxelType> cases[] = {
      {"dtype-u1", VoxelType::UInt8},      {"dtype-i1", VoxelType::Int16},
      {"dtype-le-u2", VoxelType::UInt16},  {"dtype-be-u2", VoxelType::UInt16},
      {"dtype-le-i2", VoxelType::Int16},   {"dtype-be-i2", VoxelType::Int16},
      {"dtype-le-u4", VoxelType::Float32}, {"dtype-be-u4", VoxelType::Float32},
      {"dtype-le-i4", VoxelType::Float32}, {"dtype-be-i4", VoxelType::Float32},
      {"dtype-le-f4", VoxelType::Float32}, {"dtype-be-f4", VoxelType::Float32},
      {"dtype-le-f8", VoxelType::Float32}, {"dtype-be-f8", VoxelType::Float32},
      {"order-f", VoxelType::Int16},       {"nested", VoxelType::UInt16}};
  for (const auto& [name, type] : cases) {
    SCOPED_TRACE(name);
    const Volume v = loadVolume((dir_ / name).string());
    EXPECT_EQ(v.type, type);
    expectSameValues(v, dir_ / (std::string(name) + ".expected.npy"));
  }
}

TEST_F(OmeZarrPython, MissingChunksReadAsTheFillValue) {
  const zarr::Store s = zarr::openStore(dir_ / "missing");
  bool missing = false;
  zarr::readChunk(s.levels[0].array, {1, 1, 1}, &missing);
  EXPECT_TRUE(missing);
  const Volume v = loadVolume((dir_ / "missing").string());
  EXPECT_TRUE(v.warnings.empty());
  expectSameValues(v, dir_ / "missing.expected.npy");
  EXPECT_DOUBLE_EQ(v.value(10, 9, 8), 7.0);
}

TEST_F(OmeZarrPython, NgffChannelsUnitsAndLevels) {
  const zarr::Store s = zarr::openStore(dir_ / "ngff.ome.zarr");
  ASSERT_EQ(s.levels.size(), 2u);
  EXPECT_EQ(s.channelAxis, 0);
  EXPECT_EQ(s.channelCount, 2);
  // scale z 2, y 0.5, x 0.25 micrometres.
  EXPECT_DOUBLE_EQ(s.levels[0].spacing.x, 0.25e-3);
  EXPECT_DOUBLE_EQ(s.levels[0].spacing.y, 0.5e-3);
  EXPECT_DOUBLE_EQ(s.levels[0].spacing.z, 2e-3);
  EXPECT_EQ(s.levels[1].dims, (std::array<int, 3>{6, 5, 5}));
  const Volume v = loadVolume((dir_ / "ngff.ome.zarr").string());
  ASSERT_EQ(v.channelCount(), 2);
  EXPECT_EQ(v.channelName, "DAPI");
  EXPECT_EQ(v.channel(1).channelName, "GFP");
  expectSameValues(v, dir_ / "ngff.ome.zarr.0.expected.npy");
  expectSameValues(v.channel(1), dir_ / "ngff.ome.zarr.1.expected.npy");
  // The coarser level alone: every second voxel of level 0, as Python wrote it.
  const Volume l1 = zarr::readLevel(s, 1);
  EXPECT_DOUBLE_EQ(l1.value(2, 3, 4), v.value(4, 6, 8));
  EXPECT_DOUBLE_EQ(l1.channel(1).value(5, 4, 4), v.channel(1).value(10, 8, 8));
}

TEST_F(OmeZarrPython, ATimeAxisShowsStepZeroAndSaysSo) {
  const zarr::Store s = zarr::openStore(dir_ / "time.ome.zarr");
  EXPECT_EQ(s.timeAxis, 0);
  EXPECT_EQ(s.timeSteps, 3);
  const Volume v = loadVolume((dir_ / "time.ome.zarr").string());
  EXPECT_EQ(v.channelCount(), 1);
  expectSameValues(v, dir_ / "time.ome.zarr.0.expected.npy");
  ASSERT_FALSE(v.warnings.empty());
  expectContains(v.warnings.back(), "a time series of 3 steps; showing step 0");
  // Step 2 through the store: salt 2 adds 10 to every value.
  const Volume step2 = zarr::readLevel(s, 0, 2);
  EXPECT_DOUBLE_EQ(step2.value(0, 0, 0), 10.0);
}

/// A volume with negatives, odd sides and a value scaling, for the pyramid's checks.
Volume pyramidSource(VoxelType type, int channels) {
  Volume v;
  v.dims = {13, 10, 7};
  v.spacing = {0.5, 0.75, 2.0};
  v.type = type;
  v.slope = 2.0;
  v.intercept = -1000.0;
  v.source = "pyramid-source";
  v.oriented = true;
  v.directions = glm::dmat3(0, 1, 0, -1, 0, 0, 0, 0, 1);
  v.origin = {10.0, -20.0, 30.0};
  v.orientation = "LPS from a test";
  for (int c = 0; c < channels; ++c) {
    Volume ch = v.withoutVoxels();
    ch.data.resize(ch.byteSize());
    for (std::size_t i = 0; i < ch.voxelCount(); ++i) {
      const int s = static_cast<int>((i * 37 + static_cast<std::size_t>(c) * 11) % 23);
      // A region of zeros (an empty chunk) and a blob of values around it.
      const bool zero = i % 13 < 4 && i / 130 < 4;
      if (type == VoxelType::Int16) {
        detail::putValue<std::int16_t>(ch.data.data(), i,
                                       static_cast<std::int16_t>(zero ? 0 : s - 11));
      } else if (type == VoxelType::UInt8) {
        detail::putValue<std::uint8_t>(ch.data.data(), i,
                                       static_cast<std::uint8_t>(zero ? 0 : s % 4));
      } else {
        detail::putValue<float>(ch.data.data(), i, zero ? 0.0f : static_cast<float>(s) * 0.3f);
      }
    }
    ch.updateRange();
    if (c == 0) {
      ch.channels = std::move(v.channels);
      v = std::move(ch);
    } else {
      v.channels.push_back(std::move(ch));
    }
  }
  return v;
}

void checkWithPython(const Volume& v, const fs::path& dir, const char* dtype, bool labels) {
  zarr::WriteOptions o;
  o.chunk = 4;
  o.labels = labels;
  const fs::path store = dir / "out.ome.zarr";
  const zarr::WriteReport r = zarr::writeOmeZarr(v, store.string(), o);
  EXPECT_EQ(r.levels.size(), 3u);  // 13 -> 7 -> 4
  EXPECT_GT(r.chunksEmpty, 0u);
  EXPECT_FALSE(fs::exists(store.string() + ".partial"));
  std::ofstream raw(dir / "source.raw", std::ios::binary);
  for (int c = 0; c < v.channelCount(); ++c) {
    raw.write(reinterpret_cast<const char*>(v.channel(c).data.data()),
              static_cast<std::streamsize>(v.channel(c).data.size()));
  }
  raw.close();
  const std::string cmd = std::string("/usr/bin/python3 '") + TFS_SOURCE_DIR +
                          "/tests/support/check_zarr_pyramid.py' '" + store.string() + "' '" +
                          (dir / "source.raw").string() + "' '" + dtype + "' 13,10,7," +
                          std::to_string(v.channelCount()) + " 0.5,0.75,2" +
                          (labels ? " labels" : "");
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  // And back through our reader: level 0 is the source, in its place.
  const Volume back = loadVolume(store.string());
  ASSERT_EQ(back.channelCount(), v.channelCount());
  EXPECT_EQ(back.data, v.data);
  EXPECT_EQ(back.channel(v.channelCount() - 1).data, v.channel(v.channelCount() - 1).data);
  EXPECT_DOUBLE_EQ(back.slope, v.slope);
  EXPECT_DOUBLE_EQ(back.intercept, v.intercept);
  EXPECT_TRUE(back.oriented);
  EXPECT_EQ(back.directions, v.directions);
  EXPECT_EQ(back.origin, v.origin);
  EXPECT_EQ(back.spacing, v.spacing);
}

TEST_F(OmeZarrPython, ConvertWritesAPyramidThatPythonReads) {
  const fs::path dir = test::scratchDir();
  checkWithPython(pyramidSource(VoxelType::Int16, 1), dir, "<i2", false);
}

TEST_F(OmeZarrPython, ConvertWritesChannelsAndFloats) {
  const fs::path dir = test::scratchDir();
  checkWithPython(pyramidSource(VoxelType::Float32, 2), dir, "<f4", false);
}

TEST_F(OmeZarrPython, ConvertTakesTheMostFrequentIdOfALabelMap) {
  const fs::path dir = test::scratchDir();
  checkWithPython(pyramidSource(VoxelType::UInt8, 1), dir, "u1", true);
  EXPECT_TRUE(zarr::openStore(dir / "out.ome.zarr").labels);
}

TEST(OmeZarr, DownsampleRoundsHalfUpAndKeepsTheEdge) {
  Volume v;
  v.dims = {3, 1, 1};
  v.type = VoxelType::Int16;
  v.data.resize(v.byteSize());
  const std::int16_t vals[] = {-3, -2, 5};
  std::memcpy(v.data.data(), vals, sizeof vals);
  const Volume d = zarr::downsample(v, false);
  ASSERT_EQ(d.dims, (std::array<int, 3>{2, 1, 1}));
  EXPECT_DOUBLE_EQ(d.stored(0, 0, 0), -2.0);  // -2.5 rounds half up to -2
  EXPECT_DOUBLE_EQ(d.stored(1, 0, 0), 5.0);   // the edge: the one voxel that exists
  EXPECT_DOUBLE_EQ(d.spacing.x, 2.0);
  v.dims = {4, 1, 1};
  v.type = VoxelType::UInt8;
  v.data = {3, 1, 1, 3};
  const Volume l = zarr::downsample(v, true);
  EXPECT_DOUBLE_EQ(l.stored(0, 0, 0), 1.0);  // a tie: the smallest id
  EXPECT_DOUBLE_EQ(l.stored(1, 0, 0), 1.0);
}

TEST(OmeZarr, ConvertNeverWritesOverAStore) {
  const fs::path dir = test::scratchDir();
  fs::create_directories(dir / "taken.ome.zarr");
  const Volume v = loadVolume("synthetic:sphere:8");
  expectContains(
      messageOf<InputError>([&] { zarr::writeOmeZarr(v, (dir / "taken.ome.zarr").string(), {}); }),
      "exists");
  EXPECT_TRUE(fs::is_empty(dir / "taken.ome.zarr"));
}

/// A bare store with `zarray` as its metadata.
fs::path bareStore(const fs::path& dir, const std::string& zarray) {
  fs::create_directories(dir);
  test::writeText(dir / ".zarray", zarray);
  return dir;
}

const char* kGoodArray =
    R"({"zarr_format": 2, "shape": [2, 2, 2], "chunks": [2, 2, 2], "dtype": "<u2",
        "compressor": {"id": "blosc", "cname": "lz4", "clevel": 5, "shuffle": 1},
        "fill_value": 0, "order": "C", "filters": null})";

TEST(OmeZarr, HostileArraysAreRefusedNamingTheField) {
  const fs::path dir = test::scratchDir();
  const std::pair<std::string, const char*> cases[] = {
      {R"({"zarr_format": 3, "shape": [2,2,2], "chunks": [2,2,2], "dtype": "<u2"})", "zarr_format"},
      {R"({"zarr_format": 2, "shape": [2,-2,2], "chunks": [2,2,2], "dtype": "<u2"})", "shape"},
      {R"({"zarr_format": 2, "shape": [2,2,2], "chunks": [2,2], "dtype": "<u2"})", "chunks"},
      {R"({"zarr_format": 2, "shape": [2,2,2], "chunks": [2,2,1e9], "dtype": "<u2"})", "chunks"},
      {R"({"zarr_format": 2, "shape": [2,2,2], "chunks": [2048,2048,2048], "dtype": "<u2"})",
       "1 GiB"},
      {R"({"zarr_format": 2, "shape": [2,2,2], "chunks": [2,2,2], "dtype": "<c8"})", "dtype"},
      {R"({"zarr_format": 2, "shape": [2,2,2], "chunks": [2,2,2], "dtype": "<u2",
           "compressor": {"id": "bz2"}})",
       "compressor"},
      {R"({"zarr_format": 2, "shape": [2,2,2], "chunks": [2,2,2], "dtype": "<u2",
           "filters": [{"id": "delta"}]})",
       "filters"},
      {R"({"zarr_format": 2, "shape": [2,2,2], "chunks": [2,2,2], "dtype": "<u2", "order": "K"})",
       "order"},
      {R"({"zarr_format": 2, "shape": [2,2,2], "chunks": [2,2,2], "dtype": "<u2",
           "dimension_separator": "\\"})",
       "dimension_separator"},
      {R"({"zarr_format": 2, "shape": [2,2,2], "chunks": [2,2,2], "dtype": "<u2",
           "fill_value": "lots"})",
       "fill_value"},
      {R"({"zarr_format": 2, "shape": [2,2], "chunks": [2,2], "dtype": "<u2"})", "shape"},
      {R"([1, 2, 3])", "zarr_format"},
      {R"({"zarr_format": 2, "shape": [2,2,2)", "not valid JSON"},
  };
  int n = 0;
  for (const auto& [text, field] : cases) {
    SCOPED_TRACE(text);
    const fs::path store = bareStore(dir / std::to_string(n++), text);
    const std::string m = messageOf<InputError>([&] { loadVolume(store.string()); });
    expectContains(m, ".zarray");
    expectContains(m, field);
  }
}

TEST(OmeZarr, ABadChunkIsTheFillValueWithAWarningNamingIt) {
  const fs::path dir = bareStore(test::scratchDir() / "s", kGoodArray);
  test::writeText(dir / "0.0.0", std::string(40, '\x01'));
  const Volume v = loadVolume(dir.string());
  ASSERT_EQ(v.warnings.size(), 1u);
  expectContains(v.warnings[0], "0.0.0");
  expectContains(v.warnings[0], "blosc");
  EXPECT_DOUBLE_EQ(v.range[1], 0.0);
  // A zstd chunk that is not zstd, and one cut short.
  const fs::path z = bareStore(test::scratchDir() / "z",
                               R"({"zarr_format": 2, "shape": [2,2,2], "chunks": [2,2,2],
                                   "dtype": "|u1", "compressor": {"id": "zstd"}})");
  test::writeText(z / "0.0.0", "not zstd at all");
  expectContains(loadVolume(z.string()).warnings.at(0), "corrupt zstd");
  const fs::path n = bareStore(test::scratchDir() / "n",
                               R"({"zarr_format": 2, "shape": [2,2,2], "chunks": [2,2,2],
                                   "dtype": "|u1", "compressor": null})");
  test::writeText(n / "0.0.0", "abc");
  expectContains(loadVolume(n.string()).warnings.at(0), "3 bytes, a chunk is 8");
}

TEST(OmeZarr, HostileNgffMetadataIsRefusedNamingTheField) {
  const fs::path dir = test::scratchDir();
  const std::string axes3 =
      R"("axes": [{"name": "z", "type": "space"}, {"name": "y", "type": "space"},
                  {"name": "x", "type": "space"}])";
  const std::pair<std::string, const char*> cases[] = {
      {R"({"omero": {}})", "multiscales: missing"},
      {R"({"multiscales": []})", "multiscales"},
      {R"({"multiscales": [{)" + axes3 + R"(, "datasets": []}]})", "datasets"},
      {R"({"multiscales": [{)" + axes3 + R"(, "datasets": [{"path": "../0"}]}]})", "path"},
      {R"({"multiscales": [{"axes": ["z", "y"], "datasets": [{"path": "0"}]}]})", "axes"},
      {R"({"multiscales": [{"axes": [{"name": "z", "type": "space"}, {"name": "c",
          "type": "channel"}, {"name": "x", "type": "space"}], "datasets": [{"path": "0"}]}]})",
       "last three axes"},
      {R"({"multiscales": [{)" + axes3 +
           R"(, "datasets": [{"path": "0", "coordinateTransformations": [{"type": "scale",
           "scale": [1, -1, 1]}]}]}]})",
       "scale"},
      {R"({"multiscales": [{)" + axes3 +
           R"(, "datasets": [{"path": "0", "coordinateTransformations": [{"type": "scale",
           "scale": [1, 1]}]}]}]})",
       "scale"},
      {R"({"multiscales": [{)" + axes3 +
           R"(, "datasets": [{"path": "0", "coordinateTransformations": [{"type": "shear"}]}]}]})",
       "coordinateTransformations"},
      {R"({"multiscales": [{)" + axes3 +
           R"(, "datasets": [{"path": "0", "coordinateTransformations": [{"type": "scale",
           "scale": [1e300, 1, 1]}]}]}]})",
       "must lie in [1e-9, 1e9] mm"},
      {R"({"multiscales": [{)" + axes3 + R"(, "datasets": [{"path": "0"}]}],
           "tfstudio": {"slope": 0}})",
       "tfstudio.slope"},
      {R"({"multiscales": [{)" + axes3 + R"(, "datasets": [{"path": "0"}]}],
           "tfstudio": {"directions": [[1,0,0]], "origin": [0,0,0]}})",
       "tfstudio.directions"},
  };
  int n = 0;
  for (const auto& [text, field] : cases) {
    SCOPED_TRACE(text);
    const fs::path store = dir / std::to_string(n++);
    bareStore(store / "0", kGoodArray);
    test::writeText(store / ".zgroup", R"({"zarr_format": 2})");
    test::writeText(store / ".zattrs", text);
    const std::string m = messageOf<InputError>([&] { loadVolume(store.string()); });
    expectContains(m, field);
  }
}

TEST(OmeZarr, AGroupWithoutAnImageSaysWhatToOpen) {
  const fs::path dir = test::scratchDir() / "plate.zarr";
  fs::create_directories(dir);
  test::writeText(dir / ".zgroup", R"({"zarr_format": 2})");
  expectContains(messageOf<InputError>([&] { loadVolume(dir.string()); }), ".zattrs");
  test::writeText(dir / ".zattrs", R"({"plate": {}})");
  expectContains(messageOf<InputError>([&] { loadVolume(dir.string()); }), "open the image");
}

}  // namespace
}  // namespace tfs
