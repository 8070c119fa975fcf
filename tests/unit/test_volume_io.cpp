// Volume loaders: raw and NRRD (attached, detached, gzip), synthetic volumes, and their errors.
#include <gtest/gtest.h>
#include <zlib.h>

#include <cstring>

#include "renderer/core/error.h"
#include "renderer/formats/volume/readers.h"
#include "renderer/volume/synthetic.h"
#include "test_support.h"

using namespace tfs;
using tfs::test::messageOf;
namespace fs = std::filesystem;

namespace {

std::string bytesOf(const std::vector<std::int16_t>& v, bool bigEndian = false) {
  std::string out(v.size() * 2, '\0');
  for (std::size_t i = 0; i < v.size(); ++i) {
    const auto u = static_cast<std::uint16_t>(v[i]);
    out[2 * i + (bigEndian ? 1 : 0)] = static_cast<char>(u & 0xff);
    out[2 * i + (bigEndian ? 0 : 1)] = static_cast<char>(u >> 8);
  }
  return out;
}

std::vector<std::int16_t> ramp(std::size_t n) {
  std::vector<std::int16_t> v(n);
  for (std::size_t i = 0; i < n; ++i) {
    v[i] = static_cast<std::int16_t>(static_cast<int>(i) * 37 - 1000);
  }
  return v;
}

std::string gzipped(const std::string& data) {
  z_stream zs{};
  deflateInit2(&zs, 6, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY);  // +16: gzip wrapper
  std::string out(deflateBound(&zs, static_cast<uLong>(data.size())) + 32, '\0');
  zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
  zs.avail_in = static_cast<uInt>(data.size());
  zs.next_out = reinterpret_cast<Bytef*>(out.data());
  zs.avail_out = static_cast<uInt>(out.size());
  deflate(&zs, Z_FINISH);
  out.resize(zs.total_out);
  deflateEnd(&zs);
  return out;
}

void expectContains(const std::string& msg, const std::string& part) {
  EXPECT_NE(msg.find(part), std::string::npos) << "message: " << msg << "\nexpected: " << part;
}

std::string nrrdError(const std::string& content, const std::string& name = "bad.nrrd") {
  const fs::path p = test::scratchDir() / name;
  test::writeText(p, content);
  const std::string msg = messageOf<InputError>([&] { loadNrrd(p.string()); });
  expectContains(msg, p.string());
  return msg;
}

const std::string kHeader = "NRRD0004\ntype: short\ndimension: 3\nsizes: 4 3 2\nendian: little\n";
const std::string kRawHeader = kHeader + "encoding: raw\n";

}  // namespace

TEST(RawLoader, ReadsLittleAndBigEndian) {
  const fs::path dir = test::scratchDir();
  const auto v = ramp(24);
  test::writeText(dir / "le.raw", bytesOf(v));
  test::writeText(dir / "be.raw", bytesOf(v, true));
  RawSpec spec;
  spec.dims = {4, 3, 2};
  spec.type = VoxelType::Int16;
  spec.spacing = {0.5, 0.5, 2.0};
  const Volume le = loadRaw((dir / "le.raw").string(), spec);
  spec.bigEndian = true;
  const Volume be = loadRaw((dir / "be.raw").string(), spec);
  EXPECT_EQ(le.data, be.data);
  EXPECT_DOUBLE_EQ(le.value(1, 0, 0), -963.0);
  EXPECT_DOUBLE_EQ(le.value(3, 2, 1), 23 * 37 - 1000);
  EXPECT_DOUBLE_EQ(le.range[0], -1000.0);
  EXPECT_DOUBLE_EQ(le.range[1], 23 * 37 - 1000);
  EXPECT_DOUBLE_EQ(le.extent().z, 4.0);
  EXPECT_DOUBLE_EQ(le.voxelLength(), 0.5);
}

TEST(RawLoader, TruncatedFile) {
  const fs::path p = test::scratchDir() / "short.raw";
  test::writeText(p, std::string(10, '\0'));
  RawSpec spec;
  spec.dims = {4, 4, 4};
  const auto msg = messageOf<InputError>([&] { loadRaw(p.string(), spec); });
  expectContains(msg, p.string());
  expectContains(msg, "truncated data");
  expectContains(msg, "needs 64 bytes");
}

TEST(RawLoader, DimsOverflowAreRefusedBeforeAllocating) {
  const fs::path p = test::scratchDir() / "x.raw";
  test::writeText(p, "abc");
  RawSpec spec;
  spec.dims = {2000000000, 2000000000, 2000000000};
  spec.type = VoxelType::Float32;
  expectContains(messageOf<InputError>([&] { loadRaw(p.string(), spec); }), "overflow");
  spec.dims = {0, 4, 4};
  expectContains(messageOf<InputError>([&] { loadRaw(p.string(), spec); }),
                 "expected a positive size");
}

TEST(NrrdLoader, AttachedRaw) {
  const fs::path p = test::scratchDir() / "a.nrrd";
  test::writeText(p, kRawHeader + "spacings: 0.5 0.75 2\n\n" + bytesOf(ramp(24)));
  const Volume v = loadNrrd(p.string());
  EXPECT_EQ(v.dims, (std::array<int, 3>{4, 3, 2}));
  EXPECT_EQ(v.type, VoxelType::Int16);
  EXPECT_DOUBLE_EQ(v.spacing.y, 0.75);
  EXPECT_DOUBLE_EQ(v.value(2, 1, 1), (2 + 4 + 12) * 37 - 1000);
}

TEST(NrrdLoader, DetachedHeaderWithSpaceDirectionsAndBigEndian) {
  const fs::path dir = test::scratchDir();
  test::writeText(dir / "data.raw", bytesOf(ramp(24), true));
  test::writeText(dir / "d.nhdr",
                  "NRRD0005\n# comment\ntype: int16\ndimension: 3\nsizes: 4 3 2\nendian: big\n"
                  "encoding: raw\nspace: left-posterior-superior\n"
                  "space directions: (0.9,0,0) (0,0.9,0) (0,0,1.5)\ndata file: data.raw\n");
  const Volume v = loadVolume((dir / "d.nhdr").string());
  EXPECT_DOUBLE_EQ(v.spacing.x, 0.9);
  EXPECT_DOUBLE_EQ(v.spacing.z, 1.5);
  EXPECT_DOUBLE_EQ(v.value(1, 0, 0), -963.0);
}

TEST(NrrdLoader, GzipEncoding) {
  const fs::path p = test::scratchDir() / "g.nrrd";
  test::writeText(p, kHeader + "encoding: gzip\n\n" + gzipped(bytesOf(ramp(24))));
  const Volume v = loadNrrd(p.string());
  EXPECT_DOUBLE_EQ(v.value(3, 2, 1), 23 * 37 - 1000);
}

TEST(NrrdLoader, GzipLargerThanOneReadChunkInTwoMembersInflatesWhole) {
  // 6 MiB of incompressible voxels in two gzip members: the compressed bytes arrive through the
  // loader's 4 MiB buffer in several chunks, and a member may end in the middle of one.
  const int n = 186;
  std::string voxels(static_cast<std::size_t>(n) * n * n, '\0');
  std::uint32_t h = 12345;
  for (char& c : voxels) {
    h = h * 1664525u + 1013904223u;
    c = static_cast<char>(h >> 24);
  }
  const std::size_t first = voxels.size() / 3;
  const fs::path p = test::scratchDir() / "big.nrrd";
  test::writeText(p, "NRRD0004\ntype: uchar\ndimension: 3\nsizes: " + std::to_string(n) + " " +
                         std::to_string(n) + " " + std::to_string(n) + "\nencoding: gzip\n\n" +
                         gzipped(voxels.substr(0, first)) + gzipped(voxels.substr(first)));
  const Volume v = loadNrrd(p.string());
  ASSERT_EQ(v.data.size(), voxels.size());
  EXPECT_EQ(std::memcmp(v.data.data(), voxels.data(), voxels.size()), 0);
}

TEST(NrrdLoader, FourDimensionalWithScalarAxis) {
  const fs::path p = test::scratchDir() / "4d.nrrd";
  test::writeText(p, "NRRD0004\ntype: uchar\ndimension: 4\nsizes: 1 2 2 2\nencoding: raw\n\n" +
                         std::string("\x01\x02\x03\x04\x05\x06\x07\x08", 8));
  const Volume v = loadNrrd(p.string());
  EXPECT_EQ(v.dims, (std::array<int, 3>{2, 2, 2}));
  EXPECT_DOUBLE_EQ(v.value(1, 1, 1), 8.0);
}

TEST(NrrdLoader, MissingFields) {
  expectContains(nrrdError("NRRD0004\ndimension: 3\nsizes: 4 3 2\nencoding: raw\n\n"),
                 "missing required field 'type'");
  expectContains(nrrdError("NRRD0004\ntype: uchar\ndimension: 3\nencoding: raw\n\n"),
                 "missing required field 'sizes'");
  expectContains(nrrdError("NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 2\n\n"),
                 "missing required field 'encoding'");
  expectContains(nrrdError("NRRD0004\ntype: short\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n\n"),
                 "missing required field 'endian'");
}

TEST(NrrdLoader, MalformedFields) {
  expectContains(nrrdError("NRRD0004\ntype: uchar\ndimension: 3\nsizes: 4 x 2\nencoding: raw\n\n"),
                 "sizes: 'x' is not an integer");
  expectContains(nrrdError("NRRD0004\ntype: uchar\ndimension: 3\nsizes: 4 2\nencoding: raw\n\n"),
                 "sizes: expected 3 numbers");
  expectContains(nrrdError("NRRD0004\ntype: double\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n\n"),
                 "type: 'double' is not supported");
  expectContains(
      nrrdError("NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: bzip2\n\n"),
      "encoding: 'bzip2' is not supported");
  expectContains(nrrdError("not a nrrd\n"), "not a NRRD file");
  expectContains(nrrdError(kHeader + "encoding: raw\nspacings: 1 zero 1\n\n"),
                 "'zero' is not a number");
}

TEST(NrrdLoader, SizeMismatchAndTruncatedData) {
  expectContains(nrrdError(kHeader + "encoding: raw\n\n" + std::string(10, 'x')), "truncated data");
  const std::string gz = gzipped(bytesOf(ramp(24)));
  expectContains(nrrdError(kHeader + "encoding: gzip\n\n" + gz.substr(0, gz.size() / 2)),
                 "truncated gzip data");
  expectContains(nrrdError(kHeader + "encoding: gzip\n\n" + gzipped(bytesOf(ramp(10)))),
                 "truncated gzip data");
}

TEST(NrrdLoader, CorruptGzip) {
  std::string gz = gzipped(bytesOf(ramp(24)));
  for (std::size_t i = 12; i < gz.size() - 8; ++i) {
    gz[i] = static_cast<char>(gz[i] ^ 0x5a);
  }
  expectContains(nrrdError(kHeader + "encoding: gzip\n\n" + gz), "gzip data");
}

TEST(NrrdLoader, GzipChecksumIsVerified) {
  std::string gz = gzipped(bytesOf(ramp(24)));
  gz[gz.size() - 6] = static_cast<char>(gz[gz.size() - 6] ^ 0x01);  // the CRC-32 of the data
  expectContains(nrrdError(kHeader + "encoding: gzip\n\n" + gz), "incorrect data check");
  // Cut inside the trailer: the data is complete but its checksum is missing.
  const std::string whole = gzipped(bytesOf(ramp(24)));
  expectContains(nrrdError(kHeader + "encoding: gzip\n\n" + whole.substr(0, whole.size() - 5)),
                 "truncated gzip data");
}

TEST(NrrdLoader, GzipInflatingPastTheClaimStopsAtTheClaim) {
  // 48 bytes claimed (4x3x2 shorts), 100 in the stream: the first 48 are the volume.
  const Volume v = [&] {
    const fs::path p = test::scratchDir() / "long.nrrd";
    test::writeText(p, kHeader + "encoding: gzip\n\n" + gzipped(bytesOf(ramp(50))));
    return loadVolume(p.string());
  }();
  EXPECT_EQ(v.data.size(), 48u);
}

TEST(NrrdLoader, ATinyGzipClaimingGigabytesIsRefusedWithoutAllocatingThem) {
  // 1600^3 floats (16 GB) claimed by a 100-byte file: refused as truncated, not std::bad_alloc.
  expectContains(nrrdError("NRRD0004\ntype: float\ndimension: 3\nsizes: 1000 1000 1000\n"
                           "endian: little\nencoding: gzip\n\n" +
                           gzipped(std::string(64, 'x'))),
                 "truncated gzip data: 64 of 4000000000 bytes");
}

TEST(NrrdLoader, OverflowingDims) {
  expectContains(
      nrrdError("NRRD0004\ntype: float\ndimension: 3\nsizes: 4000000000 4000000000 4000000000\n"
                "endian: little\nencoding: raw\n\nxx"),
      "too large");
  expectContains(nrrdError("NRRD0004\ntype: float\ndimension: 3\nsizes: 200000 200000 200000\n"
                           "endian: little\nencoding: raw\n\nxx"),
                 "overflow or exceed");
}

TEST(NrrdLoader, MissingDetachedDataFile) {
  expectContains(nrrdError("NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n"
                           "data file: nowhere.raw\n",
                           "d.nhdr"),
                 "cannot be opened");
}

TEST(Synthetic, MarschnerLobb) {
  const Volume v = makeSynthetic("synthetic:marschner-lobb:32");
  EXPECT_EQ(v.dims, (std::array<int, 3>{32, 32, 32}));
  EXPECT_EQ(v.type, VoxelType::UInt8);
  EXPECT_GE(v.range[0], 0.0);
  EXPECT_LE(v.range[1], 255.0);
  EXPECT_GT(v.range[1] - v.range[0], 200.0);
  // At z = -1 (first slice) the signal is high: 1 - sin(-pi/2) = 2.
  EXPECT_GT(v.value(16, 16, 0), v.value(16, 16, 31));
  EXPECT_EQ(makeSynthetic("synthetic:marschner-lobb").dims[0], 64);
}

TEST(Synthetic, ConstantAndSphere) {
  const Volume c = makeSynthetic("synthetic:constant:3,4,5:2.5");
  EXPECT_EQ(c.dims, (std::array<int, 3>{3, 4, 5}));
  EXPECT_EQ(c.type, VoxelType::Float32);
  EXPECT_DOUBLE_EQ(c.value(2, 3, 4), 2.5);
  EXPECT_DOUBLE_EQ(c.range[0], 2.5);
  const Volume s = makeSynthetic("synthetic:sphere:17");
  EXPECT_NEAR(s.value(8, 8, 8), -0.5, 1e-6);
}

TEST(Synthetic, BadSpecs) {
  expectContains(messageOf<InputError>([] { makeSynthetic("synthetic:cube"); }),
                 "unknown synthetic");
  expectContains(messageOf<InputError>([] { makeSynthetic("synthetic:marschner-lobb:abc"); }),
                 "expected an integer");
  expectContains(messageOf<InputError>([] { makeSynthetic("synthetic:constant:1,2:3"); }),
                 "expected NX,NY,NZ");
}

TEST(LoadVolume, UnknownAndMissingFiles) {
  expectContains(messageOf<InputError>([] { loadVolume("/nonexistent.nrrd"); }), "no such file");
  const fs::path p = test::scratchDir() / "v.xyz";
  test::writeText(p, "hello");
  expectContains(messageOf<InputError>([&] { loadVolume(p.string()); }), "not a volume format");
}

// One table drives detection, the Open dialog's filter and the help: every extension a reader
// takes is offered (the dialog used to miss .vdb and .tif), and content wins over the name.
TEST(LoadVolume, TheFormatTableDrivesDetectionAndTheFilter) {
  const auto exts = volumeFileExtensions();
  for (const char* e : {".nrrd", ".nhdr", ".nii", ".nii.gz", ".hdr", ".mha", ".mhd", ".dcm", ".tif",
                        ".tiff", ".vdb", ".npy", ".npz", ".plist", ".raw"}) {
    EXPECT_NE(std::find(exts.begin(), exts.end(), e), exts.end()) << e;
  }
  const std::string summary = volumeFormatSummary();
  for (const auto& f : volumeFormats()) {
    EXPECT_NE(summary.find(f.label), std::string::npos) << f.label;
    EXPECT_TRUE(f.reader != nullptr || f.refusal != nullptr) << f.label;
  }
  // An unknown file's error names the formats on one line, without the synthetic specs' syntax.
  const fs::path text = test::scratchDir() / "notes.txt";
  test::writeText(text, "hello");
  const std::string unknown = messageOf<InputError>([&] { loadVolume(text.string()); });
  expectContains(unknown, "notes.txt: not a volume format");
  expectContains(unknown, "NRRD, NIfTI");
  EXPECT_EQ(unknown.find("marschner-lobb"), std::string::npos) << unknown;
  EXPECT_EQ(unknown.find('\n'), std::string::npos) << unknown;
  // A NRRD named .npy is read as NRRD (magic bytes first).
  const fs::path p = test::scratchDir() / "really-nrrd.npy";
  test::writeText(p, "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n\n" +
                         std::string(8, '\x07'));
  const Volume v = loadVolume(p.string());
  EXPECT_EQ(v.dims, (std::array<int, 3>{2, 2, 2}));
  EXPECT_EQ(v.range[1], 7.0);
  // Recognised but not read: the refusal says what to do.
  const fs::path inv = test::scratchDir() / "x.inv3";
  test::writeText(inv, "not a tar");
  expectContains(messageOf<InputError>([&] { loadVolume(inv.string()); }), "extract it");
}

TEST(NrrdChannels, AVectorAxisFirstIsReadAsChannels) {
  // Two channels interleaved (channel fastest), uint8, 2 x 1 x 1 voxels.
  const fs::path p = test::scratchDir() / "two.nrrd";
  test::writeText(p,
                  "NRRD0004\ntype: uchar\ndimension: 4\nsizes: 2 2 1 1\nkinds: vector domain "
                  "domain domain\nspacings: NaN 2 3 4\nencoding: raw\n\n" +
                      std::string("\x0a\x14\x0b\x15", 4));
  const Volume v = loadNrrd(p.string());
  ASSERT_EQ(v.channelCount(), 2);
  EXPECT_EQ(v.dims, (std::array<int, 3>{2, 1, 1}));
  EXPECT_DOUBLE_EQ(v.value(0, 0, 0), 10.0);
  EXPECT_DOUBLE_EQ(v.value(1, 0, 0), 11.0);
  EXPECT_DOUBLE_EQ(v.channel(1).value(0, 0, 0), 20.0);
  EXPECT_DOUBLE_EQ(v.channel(1).value(1, 0, 0), 21.0);
  EXPECT_EQ(v.channel(1).range, (std::array<double, 2>{20.0, 21.0}));
  EXPECT_EQ(v.channel(1).spacing, glm::dvec3(2.0, 3.0, 4.0));
  EXPECT_EQ(v.channel(1).channelName, "channel 1");
}

TEST(NrrdChannels, HostileLayoutsAreRefused) {
  const std::string data(5 * 8, '\x01');
  expectContains(nrrdError("NRRD0004\ntype: uchar\ndimension: 4\nsizes: 5 2 2 2\nencoding: "
                           "raw\n\n" +
                           data),
                 "at most 4");
  // A space or time axis first is not a channel axis.
  expectContains(nrrdError("NRRD0004\ntype: uchar\ndimension: 4\nsizes: 2 2 2 2\nkinds: domain "
                           "domain domain domain\nencoding: raw\n\n" +
                           data),
                 "kind 'domain'");
  expectContains(nrrdError("NRRD0004\ntype: uchar\ndimension: 4\nsizes: 2 2 2 2\nkinds: time "
                           "domain domain domain\nencoding: raw\n\n" +
                           data),
                 "kind 'time'");
  // A space direction on the channel axis: four directions, not three.
  expectContains(nrrdError("NRRD0004\ntype: uchar\ndimension: 4\nsizes: 2 2 2 2\nspace: LPS\nspace "
                           "directions: (1,0,0) (1,0,0) (0,1,0) (0,0,1)\nencoding: raw\n\n" +
                           data),
                 "expected 3 vectors");
  // Too little data for the channels.
  expectContains(nrrdError("NRRD0004\ntype: uchar\ndimension: 4\nsizes: 3 2 2 2\nencoding: "
                           "raw\n\n" +
                           std::string(16, '\x01')),
                 "truncated");
}

TEST(JoinedVolumes, OrientedVolumesMeetInPatientSpaceAndUnorientedOnesAtTheirCentres) {
  // A: 10^3 voxels of 1 mm from the origin; B: 5^3 of 2 mm from (-0.5, -0.5, -0.5), its axes
  // those of A: A's voxel i (at i mm) lies in B at index (i + 0.5) / 2.
  Volume a = makeSynthetic("synthetic:constant:10,10,10:1");
  a.oriented = true;
  Volume b = makeSynthetic("synthetic:constant:5,5,5:1");
  b.oriented = true;
  b.spacing = glm::dvec3(2.0);
  b.origin = glm::dvec3(-0.5);
  const glm::dmat4 m = textureToTexture(a, b);
  for (const int i : {0, 3, 9}) {
    const double tc = (i + 0.5) / 10.0;
    const glm::dvec4 got = m * glm::dvec4(tc, tc, tc, 1.0);
    const double want = ((i + 0.5) / 2.0 + 0.5) / 5.0;
    EXPECT_NEAR(got.x, want, 1e-12) << i;
    EXPECT_NEAR(got.z, want, 1e-12) << i;
  }
  // B turned: its first axis along A's second.
  b.directions = glm::dmat3(glm::dvec3(0, 1, 0), glm::dvec3(-1, 0, 0), glm::dvec3(0, 0, 1));
  const glm::dvec4 p = textureToTexture(a, b) * glm::dvec4(0.45, 0.25, 0.5, 1.0);  // (4, 2, 4.5) mm
  EXPECT_NEAR(p.x, ((2.0 + 0.5) / 2.0 + 0.5) / 5.0, 1e-12) << "A's y is B's first axis";
  // Unoriented: centred, so equal extents coincide whatever the grids.
  Volume c = makeSynthetic("synthetic:constant:8,8,40:1");
  Volume d = makeSynthetic("synthetic:constant:4,4,20:1");
  d.spacing = glm::dvec3(2.0);
  const glm::dvec4 q = textureToTexture(c, d) * glm::dvec4(0.3, 0.7, 0.1, 1.0);
  EXPECT_NEAR(q.x, 0.3, 1e-12);
  EXPECT_NEAR(q.y, 0.7, 1e-12);
  EXPECT_NEAR(q.z, 0.1, 1e-12);
  EXPECT_NE(messageOf<InputError>([&] { textureToTexture(a, c); }).find("no patient orientation"),
            std::string::npos);
}
