// Hostile input (issue "Robustness"): what must be refused with a clear error naming the file,
// never block, never allocate what a header claims. One test per kind; later loaders follow it.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <string>

#include "renderer/core/error.h"
#include "renderer/formats/tf/preset_io.h"
#include "renderer/formats/tf/tf_formats.h"
#include "renderer/formats/volume/volume_loader.h"
#include "renderer/volume/synthetic.h"
#include "test_support.h"

namespace tfs {
namespace {
namespace fs = std::filesystem;
using test::messageOf;

void expectContains(const std::string& text, const std::string& part) {
  EXPECT_NE(text.find(part), std::string::npos) << "'" << text << "' lacks '" << part << "'";
}

TEST(HostileInput, AFifoOrADeviceIsRefusedNeverReadFrom) {
  const fs::path dir = test::scratchDir();
  const fs::path fifo = dir / "pipe.nrrd";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  // Each of these would block forever on open() or read() if it were opened.
  expectContains(messageOf<InputError>([&] { loadVolume(fifo.string()); }), "is a FIFO");
  expectContains(messageOf<InputError>([&] { loadPreset(fifo.string()); }), "is a FIFO");
  expectContains(messageOf<InputError>([&] { loadAnyTransferFunction(fifo.string()); }),
                 "is a FIFO");
  RawSpec raw;
  raw.dims = {2, 2, 2};
  expectContains(messageOf<InputError>([&] { loadVolume(fifo.string(), raw); }), "is a FIFO");
  // A detached NRRD whose data file is the FIFO.
  test::writeText(dir / "detached.nhdr",
                  "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n"
                  "data file: pipe.nrrd\n\n");
  expectContains(messageOf<InputError>([&] { loadVolume((dir / "detached.nhdr").string()); }),
                 "is a FIFO");
  // /dev/zero behind a volume's name: a device, never read to its (missing) end.
  fs::create_symlink("/dev/zero", dir / "zero.tif");
  expectContains(messageOf<InputError>([&] { loadVolume((dir / "zero.tif").string()); }),
                 "character device");
}

TEST(HostileInput, AFolderWhereATfFileIsExpected) {
  const fs::path dir = test::scratchDir();
  expectContains(messageOf<InputError>([&] { loadAnyTransferFunction(dir.string()); }),
                 "is a folder");
  expectContains(messageOf<InputError>([&] { loadPreset(dir.string()); }), "is a folder");
}

TEST(HostileInput, DeeplyNestedJsonIsRefusedBeforeParsing) {
  const fs::path dir = test::scratchDir();
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  test::writeText(dir / "deep.json", deep);
  expectContains(messageOf<InputError>([&] { loadPreset((dir / "deep.json").string()); }),
                 "nested deeper than 256 levels");
  expectContains(
      messageOf<InputError>([&] { loadAnyTransferFunction((dir / "deep.json").string()); }),
      "nested deeper");
  // Brackets inside strings do not count.
  EXPECT_NO_THROW(checkJsonDepth("{\"name\": \"" + std::string(1000, '[') + "\"}", "x.json"));
}

TEST(HostileInput, AVolumeTooBigIsRefusedBeforeAllocating) {
  expectContains(
      messageOf<InputError>([] { makeSynthetic("synthetic:constant:2048,2048,2048:1"); }),
      "more than the 16384 MiB");
}

}  // namespace
}  // namespace tfs

namespace tfs {
namespace {

TEST(HostileInput, DetachedDataOutsideTheHeadersFolderIsRefusedUnlessAllowed) {
  const fs::path dir = test::scratchDir();
  fs::create_directories(dir / "scan");
  test::writeText(dir / "secret.raw", std::string(8, '\x07'));
  test::writeText(dir / "scan" / "inside.raw", std::string(8, '\x03'));
  const std::string head = "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n";
  test::writeText(dir / "scan" / "up.nhdr", head + "data file: ../secret.raw\n\n");
  test::writeText(dir / "scan" / "abs.nhdr",
                  head + "data file: " + (dir / "secret.raw").string() + "\n\n");
  test::writeText(dir / "scan" / "ok.nhdr", head + "data file: inside.raw\n\n");
  fs::create_symlink(dir / "secret.raw", dir / "scan" / "link.raw");
  test::writeText(dir / "scan" / "link.nhdr", head + "data file: link.raw\n\n");
  test::writeText(
      dir / "scan" / "up.mhd",
      "NDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\nElementDataFile = ../secret.raw\n");
  for (const char* name : {"up.nhdr", "abs.nhdr", "link.nhdr", "up.mhd"}) {
    const std::string path = (dir / "scan" / name).string();
    const std::string message = messageOf<DataOutsideFolder>([&] { loadVolume(path); });
    expectContains(message, "outside the header's folder");
    expectContains(message, (dir / "secret.raw").string());
    expectContains(message, "--allow-outside-data");
  }
  EXPECT_DOUBLE_EQ(loadVolume((dir / "scan" / "ok.nhdr").string()).value(1, 1, 1), 3.0);
  allowDataOutsideHeaderFolder(true);
  EXPECT_DOUBLE_EQ(loadVolume((dir / "scan" / "up.nhdr").string()).value(1, 1, 1), 7.0);
  allowDataOutsideHeaderFolder(false);
}

}  // namespace
}  // namespace tfs

namespace tfs {
namespace {

TEST(HostileInput, ACountThatWouldWrapTheSizeCheck) {
  const fs::path dir = test::scratchDir();
  test::writeText(dir / "huge.1dt", "4611686018427387904\n0 0 0 0\n1 1 1 1\n");
  expectContains(
      messageOf<InputError>([&] { loadAnyTransferFunction((dir / "huge.1dt").string()); }),
      "expected 4611686018427387904 lines of r g b a, found 2");
}

}  // namespace
}  // namespace tfs

namespace tfs {
namespace {

TEST(HostileInput, JsonLibraryErrorsNameTheFile) {
  const fs::path dir = test::scratchDir();
  test::writeText(dir / "big.json",
                  R"({"format": "tfstudio.transfer-function", "version": 1,
                      "color": [{"x": 1e400, "rgb": [1, 1, 1]}], "opacity": [{"x": 0, "alpha": 1}]})");
  expectContains(messageOf<InputError>([&] { loadPreset((dir / "big.json").string()); }),
                 "big.json");
  expectContains(
      messageOf<InputError>([&] { loadAnyTransferFunction((dir / "big.json").string()); }),
      "big.json");
  test::writeText(dir / "pv.json", R"([{"Name": 5, "RGBPoints": [0, 1, 1, 1, 1, 0, 0, 0]}])");
  expectContains(
      messageOf<InputError>([&] { loadAnyTransferFunction((dir / "pv.json").string()); }),
      "pv.json");
}

}  // namespace
}  // namespace tfs
