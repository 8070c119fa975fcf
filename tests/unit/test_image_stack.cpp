// Image stacks through OpenImageIO: a folder of PNG slices, a glob, a multi-page TIFF, errors.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cstdlib>

#include "renderer/core/error.h"
#include "renderer/formats/volume/readers.h"
#include "test_support.h"

using namespace tfs;
using tfs::test::messageOf;
namespace fs = std::filesystem;

namespace {
/// Slice z of a 3x2 uint16 stack: value 1000 z + 10 y + x, with y counted from the bottom row.
std::vector<std::uint16_t> slice(int z) {
  std::vector<std::uint16_t> px(6);
  for (int row = 0; row < 2; ++row) {
    const int y = 1 - row;  // image rows go top to bottom
    for (int x = 0; x < 3; ++x) {
      px[static_cast<std::size_t>(row * 3 + x)] = static_cast<std::uint16_t>(1000 * z + 10 * y + x);
    }
  }
  return px;
}

void writePng(const fs::path& p, int z) {
  auto out = OIIO::ImageOutput::create(p.string());
  ASSERT_TRUE(out);
  OIIO::ImageSpec spec(3, 2, 1, OIIO::TypeDesc::UINT16);
  ASSERT_TRUE(out->open(p.string(), spec));
  const auto px = slice(z);
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT16, px.data()));
  out->close();
}
}  // namespace

TEST(ImageStack, FolderSortedByNumberNotByName) {
  const fs::path dir = test::scratchDir();
  // slice_10 must come after slice_9 (a plain name sort would put it first).
  for (int z : {1, 2, 9, 10}) {
    writePng(dir / ("slice_" + std::to_string(z) + ".png"), z);
  }
  test::writeText(dir / "notes.txt", "not an image");
  const Volume v = loadVolume(dir.string());
  EXPECT_EQ(v.dims, (std::array<int, 3>{3, 2, 4}));
  EXPECT_EQ(v.type, VoxelType::UInt16);
  EXPECT_DOUBLE_EQ(v.value(2, 1, 0), 1000 + 10 + 2);
  EXPECT_DOUBLE_EQ(v.value(0, 0, 3), 10000.0);
  const Volume g = loadVolume((dir / "slice_?.png").string());
  EXPECT_EQ(g.dims[2], 3);
}

TEST(ImageStack, MultiPageTiff) {
  const fs::path p = test::scratchDir() / "pages.tif";
  auto out = OIIO::ImageOutput::create(p.string());
  ASSERT_TRUE(out);
  ASSERT_TRUE(out->supports("multiimage"));
  std::vector<OIIO::ImageSpec> specs(3, OIIO::ImageSpec(3, 2, 1, OIIO::TypeDesc::UINT16));
  ASSERT_TRUE(out->open(p.string(), 3, specs.data()));
  for (int z = 0; z < 3; ++z) {
    if (z > 0) {
      ASSERT_TRUE(out->open(p.string(), specs[static_cast<std::size_t>(z)],
                            OIIO::ImageOutput::AppendSubimage));
    }
    const auto px = slice(z);
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT16, px.data()));
  }
  out->close();
  const Volume v = loadVolume(p.string());
  EXPECT_EQ(v.dims, (std::array<int, 3>{3, 2, 3}));
  EXPECT_DOUBLE_EQ(v.value(1, 0, 2), 2001.0);
}

TEST(ImageStack, Errors) {
  const fs::path dir = test::scratchDir();
  writePng(dir / "a.png", 0);
  {
    auto out = OIIO::ImageOutput::create((dir / "b.png").string());
    OIIO::ImageSpec spec(4, 4, 1, OIIO::TypeDesc::UINT16);
    out->open((dir / "b.png").string(), spec);
    std::vector<std::uint16_t> px(16, 0);
    out->write_image(OIIO::TypeDesc::UINT16, px.data());
    out->close();
  }
  const std::string msg = messageOf<InputError>([&] { loadImageStack(dir.string()); });
  EXPECT_NE(msg.find("differs from the first slice"), std::string::npos) << msg;
  EXPECT_NE(messageOf<InputError>([&] {
              loadImageStack((dir / "z*.png").string());
            }).find("no image files"),
            std::string::npos);
  test::writeText(dir / "bad.vdb", "not a vdb");
  EXPECT_NE(messageOf<InputError>([&] { loadVolume((dir / "bad.vdb").string()); }).find("bad.vdb"),
            std::string::npos);
}

TEST(OpenVdb, DenseOverTheActiveBox) {
  // Written with Debian's python3-openvdb (a test-only dependency): 5 x 4 x 3 active voxels at
  // (10, 20, 30), value 100 z + 10 y + x.
  const fs::path p = test::scratchDir() / "grid.vdb";
  const std::string script =
      "import pyopenvdb as vdb\n"
      "g = vdb.FloatGrid()\n"
      "g.name = 'density'\n"
      "a = g.getAccessor()\n"
      "for z in range(3):\n"
      "  for y in range(4):\n"
      "    for x in range(5):\n"
      "      a.setValueOn((x + 10, y + 20, z + 30), float(100 * z + 10 * y + x))\n"
      "vdb.write('" +
      p.string() + "', grids=[g])\n";
  test::writeText(p.string() + ".py", script);
  if (std::system(("/usr/bin/python3 '" + p.string() + ".py' 2> /dev/null").c_str()) != 0) {
    GTEST_SKIP() << "python3-openvdb is not installed";
  }
  const Volume v = loadVolume(p.string());
  EXPECT_EQ(v.dims, (std::array<int, 3>{5, 4, 3}));
  EXPECT_DOUBLE_EQ(v.value(0, 0, 0), 0.0);
  EXPECT_DOUBLE_EQ(v.value(4, 3, 2), 234.0);
  EXPECT_DOUBLE_EQ(v.value(1, 2, 1), 121.0);
}
