// Hostile input: what must be refused with a clear error naming the file,
// never block, never allocate what a header claims. One test per kind; later loaders follow it.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "renderer/core/error.h"
#include "renderer/formats/tf/preset_io.h"
#include "renderer/formats/tf/tf_formats.h"
#include "renderer/formats/volume/volume_loader.h"
#include "renderer/volume/synthetic.h"
#include "test_support.h"
#include "tests/support/dicom_writer.h"

namespace tfs {
namespace {
namespace fs = std::filesystem;
using test::expectContains;
using test::messageOf;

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
  const LoadOptions allow{true, std::nullopt};
  EXPECT_DOUBLE_EQ(
      loadVolume((dir / "scan" / "up.nhdr").string(), {}, nullptr, allow).value(1, 1, 1), 7.0);
  // Only that call: the next one is refused again.
  EXPECT_THROW(loadVolume((dir / "scan" / "up.nhdr").string()), DataOutsideFolder);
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

// --- Headers whose messages misled: each now names the field and what was expected -----------

struct HeaderCase {
  const char* file;
  std::string bytes;
  const char* message;
};

std::string niftiWith(int at, float value) {
  std::string h(352, '\0');
  const std::int32_t size = 348;
  std::memcpy(h.data(), &size, 4);
  const std::int16_t dims[8] = {3, 2, 2, 2, 1, 1, 1, 1};
  std::memcpy(h.data() + 40, dims, sizeof dims);
  const std::int16_t type[2] = {2, 8};  // uint8
  std::memcpy(h.data() + 70, type, sizeof type);
  const float pixdim[4] = {1, 1, 1, 1};
  std::memcpy(h.data() + 76, pixdim, sizeof pixdim);
  const float offset = 352;
  std::memcpy(h.data() + 108, &offset, 4);
  std::memcpy(h.data() + at, &value, 4);
  std::memcpy(h.data() + 344, "n+1\0", 4);
  return h + std::string(8, '\x05');
}

std::string spacedNrrd(const std::string& spacings) {
  return "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 2 2 2\nspacings: " + spacings +
         "\nencoding: raw\n\n12345678";
}

TEST(HostileInput, HeaderFieldsOutOfRangeAreNamed) {
  const fs::path dir = test::scratchDir();
  const std::string mha = "ObjectType = Image\nNDims = 3\nElementType = MET_UCHAR\n";
  const std::string npy = std::string("\x93NUMPY\x01\x00\x76\x00", 10) +
                          "{'descr': '|u1', 'fortran_order': False, 'shape': (8.5, 1, 1), }";
  const HeaderCase cases[] = {
      {"dim.mha", mha + "DimSize = 1e19 2 2\nElementDataFile = LOCAL\n",
       "DimSize: '1e19' is not a whole number from 1 to 2147483647"},
      {"ndims.mha",
       "ObjectType = Image\nNDims = 2\nDimSize = 2 2\nElementType = MET_UCHAR\n"
       "ElementDataFile = LOCAL\nxxxx",
       "NDims: '2': only 3D images are supported"},
      {"text.mha", mha + "DimSize = 2 2 2\nBinaryData = False\nElementDataFile = LOCAL\n1 2 3",
       "BinaryData = False (voxels as text) is not supported"},
      {"skip.mha", mha + "DimSize = 2 2 2\nHeaderSize = 1e9\nElementDataFile = LOCAL\n12345678",
       "HeaderSize: '1e9' is not -1 or a byte count"},
      {"nan.nrrd",
       "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 2 2 2\nspace: left-posterior-superior\n"
       "space directions: (nan,0,0) (0,1,0) (0,0,1)\nencoding: raw\n\n12345678",
       "space directions: 'nan' is not a finite number"},
      {"shape.npy", npy + std::string(128 - npy.size() - 1, ' ') + "\n" + std::string(9, '\0'),
       "shape: '8.5' is not a whole number"},
      {"tiny.nrrd", spacedNrrd("1e-40 1 1"), "spacing 1e-40 x 1 x 1: each must lie in [1e-9, 1e9]"},
      {"huge.nrrd", spacedNrrd("1e39 1 1"), "spacing 1e+39 x 1 x 1"},
      {"ratio.nrrd", spacedNrrd("1 1 1e30"), "at most 1e5 times the smallest"},
      {"offset.nii", niftiWith(108, std::numeric_limits<float>::infinity()),
       "vox_offset: inf is not a byte offset"},
      {"slope.nii", niftiWith(112, 1e38f), "scl_slope 1e+38 / scl_inter 0 are out of range"},
  };
  for (const HeaderCase& c : cases) {
    test::writeText(dir / c.file, c.bytes);
    const std::string message = messageOf<InputError>([&] { loadVolume((dir / c.file).string()); });
    expectContains(message, c.message);
    expectContains(message, c.file);
  }
}

TEST(HostileInput, MetaImageHeaderSizeSkipsBytesBeforeTheVoxels) {
  const fs::path dir = test::scratchDir();
  test::writeText(dir / "a.mhd",
                  "ObjectType = Image\nNDims = 3\nDimSize = 2 2 2\nHeaderSize = 4\n"
                  "ElementType = MET_UCHAR\nElementDataFile = a.raw\n");
  test::writeText(dir / "a.raw", "XXXX12345678");
  const Volume v = loadVolume((dir / "a.mhd").string());
  EXPECT_EQ(v.range[0], '1');
  EXPECT_EQ(v.range[1], '8');
  // -1: the voxels end the file, whatever precedes them.
  test::writeText(dir / "b.mhd",
                  "ObjectType = Image\nNDims = 3\nDimSize = 2 2 2\nHeaderSize = -1\n"
                  "ElementType = MET_UCHAR\nElementDataFile = a.raw\n");
  EXPECT_EQ(loadVolume((dir / "b.mhd").string()).range[0], '1');
}

TEST(HostileInput, AnalyzeHeaderWithoutItsImageSaysWhichFileIsMissing) {
  const fs::path dir = test::scratchDir();
  std::string hdr = niftiWith(112, 0.0f).substr(0, 348);
  std::memcpy(hdr.data() + 344, "ni1\0", 4);
  test::writeText(dir / "scan.hdr", hdr);
  expectContains(messageOf<InputError>([&] { loadVolume((dir / "scan.hdr").string()); }),
                 "scan.img is missing");
}

TEST(HostileInput, SlicerVpWithEmptyCurvesIsRefusedNotTheDefault) {
  const fs::path dir = test::scratchDir();
  test::writeText(dir / "empty.vp", "1\n1\n0.1\n0.9\n0.2\n10\n0\n0\n0\n");
  expectContains(
      messageOf<InputError>([&] { importTransferFunctions((dir / "empty.vp").string()); }),
      "scalarOpacity: the curve is empty");
  test::writeText(dir / "count.vp", "1\n1\n0.1\n0.9\n0.2\n10\n-1e300 0 0\n0\n4 0 0 0 0\n");
  expectContains(
      messageOf<InputError>([&] { importTransferFunctions((dir / "count.vp").string()); }),
      "scalarOpacity: expected a count");
}

TEST(HostileInput, ClaimsOfGigabytesInTinyFilesAreRefusedBeforeAllocating) {
  const fs::path dir = test::scratchDir();
  const fs::path kept = fs::path(TFS_SOURCE_DIR) / "tests" / "fuzz" / "regressions";
  // A 69-byte PNG whose header claims 65535 x 65535 (4 GiB of pixels).
  fs::create_directories(dir / "stack");
  fs::copy_file(kept / "png-stack" / "claims-65535-squared.png", dir / "stack" / "big.png");
  expectContains(messageOf<InputError>([&] { loadVolume((dir / "stack").string()); }),
                 "claims 65535x65535 (4294836225 bytes), more than its 69 bytes can hold");
  // A 242-byte PNG (fuzz finding) whose tEXt chunk claims 1.7 GB: libpng allocated and cleared
  // that much, seconds per file, before finding the file short. Refused from the chunk lengths.
  fs::create_directories(dir / "text");
  fs::copy_file(kept / "png-stack" / "text-chunk-claims-1.7-gb.png", dir / "text" / "slice.png");
  expectContains(messageOf<InputError>([&] { loadVolume((dir / "text").string()); }),
                 "PNG chunk tEXt at byte 54 claims 1761607801 bytes, more than the file's 242");
  // A 300-byte .npz whose zip directory claims a 3.75 GiB member: read as it comes, and found
  // short, not allocated up front.
  fs::copy_file(kept / "npz" / "directory-claims-4-gib.npz", dir / "claim.npz");
  expectContains(messageOf<InputError>([&] { loadVolume((dir / "claim.npz").string()); }),
                 "claim.npz");
}

TEST(HostileInput, TextHeadersOverBinaryZerosEndAtABoundedLine) {
  const fs::path dir = test::scratchDir();
  const std::string zeros(1 << 20, '\0');  // what /dev/zero copied into a file looks like
  test::writeText(dir / "zeros.mha", zeros);
  expectContains(messageOf<InputError>([&] { loadVolume((dir / "zeros.mha").string()); }),
                 "not a text header");
  test::writeText(dir / "zeros.nrrd", "NRRD0004\n" + zeros);
  expectContains(messageOf<InputError>([&] { loadVolume((dir / "zeros.nrrd").string()); }),
                 "not a text header");
}

TEST(HostileInput, AFullDiskLeavesTheOldFileIntactAndSaysSo) {
  // A full disk, simulated: in a child process, files may not grow past 64 bytes (RLIMIT_FSIZE;
  // the write fails with EFBIG, SIGXFSZ ignored). Every save there must fail with a message and
  // leave the previous file as it was, with no temporary file behind.
  const fs::path dir = test::scratchDir();
  const fs::path target = dir / "preset.json";
  const std::string old = "{\"old\": true}";
  test::writeText(target, old);
  TransferFunction tf = loadPreset(fs::path(TFS_SOURCE_DIR) / "resources/presets/ct-bone.json");
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{64, 64};
    setrlimit(RLIMIT_FSIZE, &limit);
    int code = 0;
    try {
      savePreset(tf, target.string());
      code = 1;  // it claimed success
    } catch (const Error& e) {
      code = std::string(e.what()).find("preset.json: cannot write") != std::string::npos ? 0 : 2;
    }
    _exit(code);
  }
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "1: the save claimed success; 2: the message lacks the file";
  EXPECT_EQ(test::readText(target), old);
  int files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) {
    ++files;
  }
  EXPECT_EQ(files, 1) << "a temporary file was left behind";
}

// --- DICOM: GDCM aborts on some corrupt files; they are read in a child process -----------------

namespace dicom {

std::string ramp(int n) {
  std::string bytes(static_cast<std::size_t>(n * n), '\0');
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    bytes[i] = static_cast<char>(i % 251);
  }
  return bytes;
}

/// A series of `count` slices 2 mm apart along z in `dir`, positions given by `z` (mm).
void writeSeries(const fs::path& dir, const std::vector<double>& z, const std::string& series) {
  fs::create_directories(dir);
  for (std::size_t i = 0; i < z.size(); ++i) {
    test::DicomSliceSpec spec;
    spec.position = {0.0, 0.0, z[i]};
    spec.series = series;
    ASSERT_TRUE(test::writeDicomSlice(dir / (series + "_" + std::to_string(i) + ".dcm"), spec,
                                      ramp(spec.size)));
  }
}

/// Replaces the first occurrence of `from` in the file by `to` (same length).
void patch(const fs::path& file, const std::string& from, const std::string& to) {
  std::string bytes = test::readText(file);
  const std::size_t at = bytes.find(from);
  ASSERT_NE(at, std::string::npos) << file;
  bytes.replace(at, from.size(), to);
  test::writeText(file, bytes);
}

}  // namespace dicom

TEST(HostileDicom, FilesCutShortAnywhereAreRefusedNamingTheFile) {
  const fs::path dir = test::scratchDir();
  dicom::writeSeries(dir / "good", {0.0}, "1.2.3");
  const fs::path good = dir / "good" / "1.2.3_0.dcm";
  const std::string bytes = test::readText(good);
  // Every length through the header (GDCM asserted on 132 and 523 bytes of a real file), then
  // the pixel data one byte short.
  std::vector<std::size_t> lengths;
  for (std::size_t n = 0; n < bytes.size() - 128; n += 7) {
    lengths.push_back(n);
  }
  lengths.push_back(bytes.size() - 1);
  for (const std::size_t n : lengths) {
    const fs::path cut = dir / ("cut" + std::to_string(n) + ".dcm");
    test::writeText(cut, bytes.substr(0, n));
    try {
      loadVolume(cut.string());
      ADD_FAILURE() << "a file cut at " << n << " of " << bytes.size() << " bytes was accepted";
    } catch (const InputError& e) {
      expectContains(e.what(), cut.string());
    }
  }
}

TEST(HostileDicom, BitDepthsGdcmCannotRepresentAreRefused) {
  const fs::path dir = test::scratchDir();
  dicom::writeSeries(dir, {0.0}, "1.2.3");
  const fs::path file = dir / "1.2.3_0.dcm";
  // (0028,0100) BitsAllocated, implicit VR little endian (what GDCM writes): tag, length 2,
  // value 16.
  const std::string tag16("\x28\x00\x00\x01\x02\x00\x00\x00\x10\x00", 10);
  for (const char bits : {'\x01', '\x0c'}) {
    fs::copy_file(file, dir / "odd.dcm", fs::copy_options::overwrite_existing);
    dicom::patch(dir / "odd.dcm", tag16,
                 std::string("\x28\x00\x00\x01\x02\x00\x00\x00", 8) + bits + '\0');
    expectContains(messageOf<InputError>([&] { loadVolume((dir / "odd.dcm").string()); }),
                   "BitsAllocated " + std::to_string(int(bits)) + " is not supported");
  }
}

TEST(HostileDicom, AnElementLengthOf0xFFFFIsRefused) {
  const fs::path dir = test::scratchDir();
  dicom::writeSeries(dir, {0.0}, "1.2.3");
  const fs::path file = dir / "1.2.3_0.dcm";
  // The Modality element's length (2, "MR") claimed as 0xFFFF.
  dicom::patch(file, std::string("\x08\x00\x60\x00\x02\x00\x00\x00", 8),
               std::string("\x08\x00\x60\x00\xff\xff\x00\x00", 8));
  expectContains(messageOf<InputError>([&] { loadVolume(file.string()); }), file.string());
}

TEST(HostileDicom, ACorruptSliceInAFolderIsSkippedWithAWarning) {
  const fs::path dir = test::scratchDir();
  dicom::writeSeries(dir, {0.0, 2.0, 4.0, 6.0}, "1.2.3");
  test::writeText(dir / "broken.dcm", test::readText(dir / "1.2.3_0.dcm").substr(0, 132));
  const Volume v = loadVolume(dir.string());
  EXPECT_EQ(v.dims[2], 4);
  ASSERT_EQ(v.warnings.size(), 1u);
  expectContains(v.warnings[0], "broken.dcm");
}

TEST(HostileDicom, ADuplicateSliceIsKeptOnceWithAWarning) {
  const fs::path dir = test::scratchDir();
  dicom::writeSeries(dir, {0.0, 2.0, 2.0, 4.0}, "1.2.3");
  const Volume v = loadVolume(dir.string());
  EXPECT_EQ(v.dims[2], 3);
  EXPECT_NEAR(v.spacing.z, 2.0, 1e-9);
  ASSERT_EQ(v.warnings.size(), 1u);
  expectContains(v.warnings[0], "duplicate slice");
}

TEST(HostileDicom, AMissingSliceIsRefusedNotAveragedOver) {
  const fs::path dir = test::scratchDir();
  dicom::writeSeries(dir, {0.0, 2.0, 4.0, 8.0, 10.0}, "1.2.3");
  const std::string message = messageOf<InputError>([&] { loadVolume(dir.string()); });
  expectContains(message, "not evenly spaced");
  expectContains(message, "missing slices");
}

TEST(HostileDicom, MixedSeriesLoadTheLargestWithAWarning) {
  const fs::path dir = test::scratchDir();
  dicom::writeSeries(dir, {0.0, 2.0, 4.0}, "1.2.3");
  dicom::writeSeries(dir, {0.0, 5.0}, "1.2.4");
  const Volume v = loadVolume(dir.string());
  EXPECT_EQ(v.dims[2], 3);
  EXPECT_NEAR(v.spacing.z, 2.0, 1e-9);
  ASSERT_EQ(v.warnings.size(), 1u);
  expectContains(v.warnings[0], "holds 2 series");
  expectContains(v.warnings[0], "1.2.3");
}

TEST(HostileDicom, InconsistentOrientationIsRefused) {
  const fs::path dir = test::scratchDir();
  dicom::writeSeries(dir, {0.0, 2.0}, "1.2.3");
  test::DicomSliceSpec tilted;
  tilted.position = {0.0, 0.0, 4.0};
  tilted.series = "1.2.3";
  tilted.row = {0.0, 1.0, 0.0};
  tilted.col = {1.0, 0.0, 0.0};
  ASSERT_TRUE(test::writeDicomSlice(dir / "tilted.dcm", tilted, dicom::ramp(8)));
  expectContains(messageOf<InputError>([&] { loadVolume(dir.string()); }),
                 "Image Orientation (Patient) differs");
}

TEST(HostileDicom, SymlinkLoopsInAFolderAreSkippedWithAWarning) {
  const fs::path dir = test::scratchDir();
  dicom::writeSeries(dir, {0.0, 2.0}, "1.2.3");
  fs::create_symlink("loop_b.dcm", dir / "loop_a.dcm");
  fs::create_symlink("loop_a.dcm", dir / "loop_b.dcm");
  const Volume v = loadVolume(dir.string());
  EXPECT_EQ(v.dims[2], 2);
  ASSERT_EQ(v.warnings.size(), 2u);
  expectContains(v.warnings[0] + v.warnings[1], "loop_a.dcm: skipped");
  expectContains(v.warnings[0], "Too many levels of symbolic links");
}

}  // namespace
}  // namespace tfs
