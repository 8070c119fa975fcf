// NIfTI, NumPy, MetaImage, InVesalius and DICOM loaders: small files written here, the sample
// scans when scripts/fetch-samples has fetched them, and one clear error per kind of bad input.
#include <gtest/gtest.h>
#include <zip.h>
#include <zlib.h>

#include <cstring>

#include "renderer/core/error.h"
#include "renderer/formats/volume/readers.h"
#include "test_support.h"

using namespace tfs;
using tfs::test::messageOf;
namespace fs = std::filesystem;

namespace {

void expectContains(const std::string& msg, const std::string& part) {
  EXPECT_NE(msg.find(part), std::string::npos) << "message: " << msg << "\nexpected: " << part;
}

template <typename T>
void putAt(std::string& s, std::size_t offset, T v) {
  std::memcpy(s.data() + offset, &v, sizeof v);
}

/// A NIfTI-1 single file (.nii): 348-byte header, 4 bytes of extension flag, data at 352.
std::string nifti1(short datatype, short bitpix, std::array<short, 3> dims,
                   std::array<float, 3> pixdim, float slope, float inter, const std::string& data) {
  std::string h(352, '\0');
  putAt<int>(h, 0, 348);
  putAt<short>(h, 40, 3);
  putAt<short>(h, 42, dims[0]);
  putAt<short>(h, 44, dims[1]);
  putAt<short>(h, 46, dims[2]);
  for (int i = 3; i < 7; ++i) {
    putAt<short>(h, 42 + 2 * static_cast<std::size_t>(i), 1);
  }
  putAt<short>(h, 70, datatype);
  putAt<short>(h, 72, bitpix);
  putAt<float>(h, 76, 1.0f);
  putAt<float>(h, 80, pixdim[0]);
  putAt<float>(h, 84, pixdim[1]);
  putAt<float>(h, 88, pixdim[2]);
  putAt<float>(h, 108, 352.0f);  // vox_offset
  putAt<float>(h, 112, slope);
  putAt<float>(h, 116, inter);
  std::memcpy(h.data() + 344, "n+1\0", 4);
  return h + data;
}

std::string int16s(std::initializer_list<int> values) {
  std::string out;
  for (int v : values) {
    const auto s = static_cast<std::int16_t>(v);
    out.append(reinterpret_cast<const char*>(&s), 2);
  }
  return out;
}

std::string npy(const std::string& descr, bool fortran, const std::string& shape,
                const std::string& data) {
  std::string dict = "{'descr': '" + descr + "', 'fortran_order': " + (fortran ? "True" : "False") +
                     ", 'shape': " + shape + ", }";
  while ((10 + dict.size() + 1) % 64 != 0) {
    dict += ' ';
  }
  dict += '\n';
  std::string out = "\x93NUMPY";
  out += '\x01';
  out += '\x00';
  out += static_cast<char>(dict.size() & 0xff);
  out += static_cast<char>(dict.size() >> 8);
  return out + dict + data;
}

void writeZip(const fs::path& path, const std::string& member, const std::string& content) {
  int err = 0;
  zip_t* z = zip_open(path.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &err);
  ASSERT_NE(z, nullptr);
  auto* copy = static_cast<char*>(std::malloc(content.size()));
  std::memcpy(copy, content.data(), content.size());
  zip_source_t* src = zip_source_buffer(z, copy, content.size(), 1);
  ASSERT_GE(zip_file_add(z, member.c_str(), src, ZIP_FL_OVERWRITE), 0);
  ASSERT_EQ(zip_close(z), 0);
}

std::string samples() {
  if (const char* d = std::getenv("TFS_SAMPLES_DIR"); d != nullptr && *d != '\0') {
    return d;
  }
  const char* home = std::getenv("HOME");
  return std::string(home ? home : "") + "/.cache/tfstudio/samples";
}

}  // namespace

TEST(Nifti, ReadsHeaderDataSpacingAndScaling) {
  const fs::path p = test::scratchDir() / "v.nii";
  test::writeText(p, nifti1(4 /*DT_INT16*/, 16, {2, 2, 2}, {0.5f, 0.75f, 2.0f}, 2.0f, -1024.0f,
                            int16s({0, 1, 2, 3, 4, 5, 6, 7})));
  const Volume v = loadNifti(p.string());
  EXPECT_EQ(v.dims, (std::array<int, 3>{2, 2, 2}));
  EXPECT_EQ(v.type, VoxelType::Int16);
  EXPECT_DOUBLE_EQ(v.spacing.y, 0.75);
  EXPECT_DOUBLE_EQ(v.value(1, 1, 1), 7 * 2.0 - 1024.0);
  EXPECT_DOUBLE_EQ(v.range[0], -1024.0);
}

TEST(Nifti, Errors) {
  const fs::path dir = test::scratchDir();
  test::writeText(dir / "short.nii", nifti1(4, 16, {4, 4, 4}, {1, 1, 1}, 0, 0, int16s({1, 2, 3})));
  expectContains(messageOf<InputError>([&] { loadNifti((dir / "short.nii").string()); }),
                 "truncated");
  test::writeText(dir / "junk.nii", std::string(400, 'x'));
  expectContains(messageOf<InputError>([&] { loadNifti((dir / "junk.nii").string()); }),
                 "junk.nii");
  test::writeText(dir / "rgb.nii", nifti1(128 /*DT_RGB24*/, 24, {1, 1, 1}, {1, 1, 1}, 0, 0, "abc"));
  expectContains(messageOf<InputError>([&] { loadNifti((dir / "rgb.nii").string()); }),
                 "not supported");
}

TEST(NumPy, COrderAndFortranOrder) {
  const fs::path dir = test::scratchDir();
  const std::string data = int16s({0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11});
  // C order, shape (z, y, x) = (2, 3, 2): element [z][y][x] at x + 2 (y + 3 z).
  test::writeText(dir / "c.npy", npy("<i2", false, "(2, 3, 2)", data));
  const Volume c = loadNpy((dir / "c.npy").string());
  EXPECT_EQ(c.dims, (std::array<int, 3>{2, 3, 2}));
  EXPECT_DOUBLE_EQ(c.value(1, 2, 1), 11.0);
  // Fortran order, shape (x, y, z) = (2, 3, 2): the same bytes, x fastest.
  test::writeText(dir / "f.npy", npy("<i2", true, "(2, 3, 2)", data));
  const Volume f = loadNpy((dir / "f.npy").string());
  EXPECT_EQ(f.dims, (std::array<int, 3>{2, 3, 2}));
  EXPECT_DOUBLE_EQ(f.value(1, 2, 1), 11.0);
  // float64 is converted to float32.
  std::string doubles(8 * 8, '\0');
  for (int i = 0; i < 8; ++i) {
    putAt<double>(doubles, static_cast<std::size_t>(i) * 8, i * 0.5);
  }
  test::writeText(dir / "d.npy", npy("<f8", false, "(2, 2, 2)", doubles));
  const Volume d = loadNpy((dir / "d.npy").string());
  EXPECT_EQ(d.type, VoxelType::Float32);
  EXPECT_DOUBLE_EQ(d.value(1, 1, 1), 3.5);
}

TEST(NumPy, NpzArchive) {
  const fs::path dir = test::scratchDir();
  writeZip(dir / "v.npz", "arr_0.npy",
           npy("|u1", false, "(2, 2, 2)", std::string("\x01\x02\x03\x04\x05\x06\x07\x08", 8)));
  const Volume v = loadNpz((dir / "v.npz").string());
  EXPECT_DOUBLE_EQ(v.value(1, 1, 1), 8.0);
  writeZip(dir / "none.npz", "readme.txt", "hello");
  expectContains(messageOf<InputError>([&] { loadNpz((dir / "none.npz").string()); }),
                 "holds no .npy array");
  test::writeText(dir / "bad.npz", "not a zip");
  expectContains(messageOf<InputError>([&] { loadNpz((dir / "bad.npz").string()); }),
                 "not a readable .npz");
}

TEST(NumPy, Errors) {
  const fs::path dir = test::scratchDir();
  test::writeText(dir / "a.npy", npy("<i2", false, "(4, 4, 4)", int16s({1, 2})));
  expectContains(messageOf<InputError>([&] { loadNpy((dir / "a.npy").string()); }),
                 "truncated data");
  test::writeText(dir / "b.npy", npy("<c8", false, "(1, 1, 1)", std::string(8, '\0')));
  expectContains(messageOf<InputError>([&] { loadNpy((dir / "b.npy").string()); }),
                 "descr: '<c8' is not supported");
  test::writeText(dir / "c.npy", npy("<i2", false, "(4, 4)", int16s({1})));
  expectContains(messageOf<InputError>([&] { loadNpy((dir / "c.npy").string()); }),
                 "expected a 3D array");
  test::writeText(dir / "d.npy", npy("<u1", false, "(100000, 100000, 100000)", "x"));
  expectContains(messageOf<InputError>([&] { loadNpy((dir / "d.npy").string()); }),
                 "overflow or exceed");
  test::writeText(dir / "e.npy", "plain text");
  expectContains(messageOf<InputError>([&] { loadNpy((dir / "e.npy").string()); }),
                 "not a NumPy .npy file");
}

TEST(MetaImage, AttachedDetachedAndCompressed) {
  const fs::path dir = test::scratchDir();
  const std::string data = int16s({10, 20, 30, 40, 50, 60, 70, 80});
  const std::string header =
      "ObjectType = Image\nNDims = 3\nDimSize = 2 2 2\nElementSpacing = 0.5 0.5 3\n"
      "ElementType = MET_SHORT\n";
  test::writeText(dir / "a.mha", header + "ElementDataFile = LOCAL\n" + data);
  EXPECT_DOUBLE_EQ(loadMetaImage((dir / "a.mha").string()).value(1, 1, 1), 80.0);
  test::writeText(dir / "b.raw", data);
  test::writeText(dir / "b.mhd", header + "ElementDataFile = b.raw\n");
  const Volume b = loadMetaImage((dir / "b.mhd").string());
  EXPECT_DOUBLE_EQ(b.spacing.z, 3.0);
  EXPECT_DOUBLE_EQ(b.value(0, 1, 0), 30.0);
  std::string packed(compressBound(static_cast<uLong>(data.size())), '\0');
  uLongf n = static_cast<uLongf>(packed.size());
  compress(reinterpret_cast<Bytef*>(packed.data()), &n, reinterpret_cast<const Bytef*>(data.data()),
           static_cast<uLong>(data.size()));
  packed.resize(n);
  test::writeText(dir / "c.mha",
                  header + "CompressedData = True\nElementDataFile = LOCAL\n" + packed);
  EXPECT_DOUBLE_EQ(loadMetaImage((dir / "c.mha").string()).value(1, 0, 1), 60.0);
}

TEST(MetaImage, Errors) {
  const fs::path dir = test::scratchDir();
  test::writeText(dir / "a.mha", "NDims = 3\nDimSize = 2 2 2\nElementDataFile = LOCAL\nxx");
  expectContains(messageOf<InputError>([&] { loadMetaImage((dir / "a.mha").string()); }),
                 "missing required field 'ElementType'");
  test::writeText(
      dir / "b.mha",
      "NDims = 3\nDimSize = 2 x 2\nElementType = MET_UCHAR\nElementDataFile = LOCAL\nxx");
  expectContains(messageOf<InputError>([&] { loadMetaImage((dir / "b.mha").string()); }),
                 "'x' is not a number");
  test::writeText(
      dir / "c.mha",
      "NDims = 3\nDimSize = 4 4 4\nElementType = MET_UCHAR\nElementDataFile = LOCAL\nxx");
  expectContains(messageOf<InputError>([&] { loadMetaImage((dir / "c.mha").string()); }),
                 "truncated data");
  test::writeText(dir / "d.mha",
                  "NDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\nCompressedData = True\n"
                  "ElementDataFile = LOCAL\nnot zlib at all");
  expectContains(messageOf<InputError>([&] { loadMetaImage((dir / "d.mha").string()); }),
                 "corrupt compressed data");
  test::writeText(
      dir / "e.mha",
      "NDims = 3\nDimSize = 2 2 2\nElementType = MET_DOUBLE\nElementDataFile = LOCAL\n");
  expectContains(messageOf<InputError>([&] { loadMetaImage((dir / "e.mha").string()); }),
                 "not supported");
}

TEST(InVesalius, MainPlistAndMatrix) {
  const fs::path dir = test::scratchDir();
  test::writeText(dir / "matrix.dat", int16s({-1000, 0, 100, 200, 300, 400, 500, 3000}));
  test::writeText(dir / "main.plist", R"(<?xml version="1.0" encoding="UTF-8"?>
<plist version="1.0"><dict>
  <key>matrix</key><dict><key>dtype</key><string>int16</string><key>filename</key><string>matrix.dat</string>
  <key>shape</key><array><integer>2</integer><integer>2</integer><integer>2</integer></array></dict>
  <key>spacing</key><array><real>0.9</real><real>0.9</real><real>1.5</real></array>
</dict></plist>)");
  const Volume v = loadInVesalius(dir.string());
  EXPECT_EQ(v.dims, (std::array<int, 3>{2, 2, 2}));
  EXPECT_DOUBLE_EQ(v.spacing.z, 1.5);
  EXPECT_DOUBLE_EQ(v.value(1, 1, 1), 3000.0);
  EXPECT_FALSE(v.oriented) << "no acquisition plane recorded: voxel axes";
  test::writeText(dir / "main.plist", R"(<?xml version="1.0" encoding="UTF-8"?>
<plist version="1.0"><dict>
  <key>matrix</key><dict><key>dtype</key><string>int16</string><key>filename</key><string>matrix.dat</string>
  <key>shape</key><array><integer>2</integer><integer>2</integer><integer>2</integer></array></dict>
  <key>orientation</key><integer>1</integer>
  <key>spacing</key><array><real>0.9</real><real>0.9</real><real>1.5</real></array>
</dict></plist>)");
  const Volume axial = loadInVesalius(dir.string());
  ASSERT_TRUE(axial.oriented);
  // Axial: i -> patient left, j -> anterior (InVesalius stores rows flipped), k -> superior.
  EXPECT_EQ(axial.directions[0], glm::dvec3(1, 0, 0));
  EXPECT_EQ(axial.directions[1], glm::dvec3(0, -1, 0));
  EXPECT_EQ(axial.directions[2], glm::dvec3(0, 0, 1));
  expectContains(axial.orientation, "InVesalius axial");
  test::writeText(dir / "main.plist",
                  "<plist><dict><key>name</key><string>x</string></dict></plist>");
  expectContains(messageOf<InputError>([&] { loadInVesalius(dir.string()); }),
                 "missing key 'matrix'");
  test::writeText(dir / "main.plist", "<plist><dict");
  expectContains(messageOf<InputError>([&] { loadInVesalius(dir.string()); }),
                 "not a readable plist");
}

TEST(Dicom, NotDicomAndEmptyFolder) {
  const fs::path dir = test::scratchDir();
  test::writeText(dir / "x.dcm", "definitely not DICOM");
  expectContains(messageOf<InputError>([&] { loadDicom((dir / "x.dcm").string()); }),
                 "not a readable DICOM image");
  fs::create_directories(dir / "empty");
  expectContains(messageOf<InputError>([&] { loadDicom((dir / "empty").string()); }),
                 "holds no files");
  expectContains(messageOf<InputError>([&] { loadDicom(dir.string()); }),
                 "no DICOM image in the folder");
}

// ---- the sample scans (scripts/fetch-samples) ----
namespace {
bool haveSample(const std::string& name) { return fs::exists(fs::path(samples()) / name); }
}  // namespace

TEST(Samples, HeadCtFromInVesalius) {
  if (!haveSample("cranium/main.plist")) {
    GTEST_SKIP() << "run scripts/fetch-samples";
  }
  const Volume v = loadVolume(samples() + "/cranium");
  EXPECT_EQ(v.dims, (std::array<int, 3>{256, 256, 108}));
  EXPECT_EQ(v.type, VoxelType::Int16);
  EXPECT_NEAR(v.spacing.x, 0.957, 1e-3);
  EXPECT_DOUBLE_EQ(v.spacing.z, 1.5);
  EXPECT_LT(v.range[0], -900.0);  // air in Hounsfield units
  EXPECT_GT(v.range[1], 1500.0);  // bone
}

TEST(Samples, MriHeadNifti) {
  if (!haveSample("ch2.nii.gz")) {
    GTEST_SKIP() << "run scripts/fetch-samples";
  }
  const Volume v = loadVolume(samples() + "/ch2.nii.gz");
  EXPECT_EQ(v.dims, (std::array<int, 3>{181, 217, 181}));
  EXPECT_EQ(v.type, VoxelType::UInt8);
  EXPECT_DOUBLE_EQ(v.spacing.x, 1.0);
}

TEST(Samples, StentNpz) {
  if (!haveSample("stent.npz")) {
    GTEST_SKIP() << "run scripts/fetch-samples";
  }
  const Volume v = loadVolume(samples() + "/stent.npz");
  EXPECT_EQ(v.dims, (std::array<int, 3>{128, 128, 256}));
  EXPECT_EQ(v.type, VoxelType::Int16);
}

TEST(Samples, DicomSeriesSortedByPosition) {
  if (!haveSample("dicom-brain/brain_001.dcm")) {
    GTEST_SKIP() << "run scripts/fetch-samples";
  }
  const Volume v = loadVolume(samples() + "/dicom-brain");
  EXPECT_EQ(v.dims, (std::array<int, 3>{256, 256, 20}));
  EXPECT_GT(v.spacing.z, 0.0);
  EXPECT_GT(v.range[1], v.range[0]);
}

TEST(NiftiChannels, Dim5IsReadAsChannelsOneVolumeAfterAnother) {
  // dim[5] = 2 (intent vector): channel 0's 2 x 1 x 1 voxels, then channel 1's.
  std::string file = nifti1(4, 16, {2, 1, 1}, {1, 1, 1}, 0, 0, int16s({1, 2, 30, 40}));
  putAt<short>(file, 40, 5);
  putAt<short>(file, 50, 2);
  const fs::path p = test::scratchDir() / "two.nii";
  test::writeText(p, file);
  const Volume v = loadNifti(p.string());
  ASSERT_EQ(v.channelCount(), 2);
  EXPECT_DOUBLE_EQ(v.value(1, 0, 0), 2.0);
  EXPECT_DOUBLE_EQ(v.channel(1).value(0, 0, 0), 30.0);
  EXPECT_DOUBLE_EQ(v.channel(1).value(1, 0, 0), 40.0);
  putAt<short>(file, 50, 5);
  test::writeText(p, file + int16s({1, 2, 3, 4, 5, 6}));
  EXPECT_NE(messageOf<InputError>([&] { loadNifti(p.string()); }).find("at most 4"),
            std::string::npos);
}
