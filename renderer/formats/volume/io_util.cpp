// Helpers the volume readers share; see io_util.h.
#include "renderer/formats/volume/io_util.h"

#include <atomic>

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "renderer/core/error.h"
#include "renderer/core/files.h"

namespace tfs::detail {
namespace fs = std::filesystem;

void noteFirstStep(Volume& v, const std::string& source, std::size_t steps, const char* what,
                   const std::string& shown) {
  if (steps > 1) {
    v.warnings.push_back(source + ": a time series of " + std::to_string(steps) + " " + what +
                         "; showing step 0" + (shown.empty() ? "" : ", " + shown) +
                         " (--time picks another)");
  }
}

void reportProgress(LoadControl* control, double fraction) {
  if (control != nullptr) {
    control->progress = static_cast<float>(fraction);
    if (control->cancel) {
      throw LoadCancelled();
    }
  }
}

namespace {
const LoadOptions kDefaultOptions;
thread_local const LoadOptions* tCurrent = &kDefaultOptions;
}  // namespace

const LoadOptions& currentLoadOptions() { return *tCurrent; }
ScopedLoadOptions::ScopedLoadOptions(const LoadOptions& options) : previous_(tCurrent) {
  tCurrent = &options;
}
ScopedLoadOptions::~ScopedLoadOptions() { tCurrent = previous_; }

std::string detachedDataPath(const std::string& header, const std::string& field,
                             const std::string& name) {
  const fs::path folder = fs::path(header).parent_path();
  fs::path p(name);
  if (p.is_relative()) {
    p = folder / p;
  }
  std::error_code ec;
  const fs::path resolved = fs::weakly_canonical(p, ec);
  const fs::path home = fs::weakly_canonical(folder.empty() ? fs::path(".") : folder, ec);
  const fs::path rel = resolved.lexically_relative(home);
  const bool inside = !rel.empty() && *rel.begin() != "..";
  if (!inside && !currentLoadOptions().allowDataOutsideHeaderFolder) {
    throw DataOutsideFolder(header + ": " + field + " '" + name + "' is " + resolved.string() +
                                ", outside the header's folder " + home.string() +
                                "; refused so that a file cannot make TF Studio read any file "
                                "(--allow-outside-data allows it; the GUI asks)",
                            resolved.string());
  }
  return p.string();
}

std::uintmax_t fileSizeOrThrow(const std::string& path) {
  requireRegularFile(path, "data");
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (ec) {
    throw InputError(path + ": cannot read file: " + ec.message());
  }
  return size;
}

void swapBytes(std::vector<std::uint8_t>& data, std::size_t width) {
  if (width <= 1) {
    return;
  }
  for (std::size_t i = 0; i + width <= data.size(); i += width) {
    std::reverse(data.begin() + static_cast<std::ptrdiff_t>(i),
                 data.begin() + static_cast<std::ptrdiff_t>(i + width));
  }
}

void readExactly(std::ifstream& in, std::uint8_t* dst, std::size_t bytes, const std::string& path,
                 std::size_t offset, LoadControl* control) {
  constexpr std::size_t kChunk = std::size_t{8} << 20;
  in.seekg(static_cast<std::streamoff>(offset));
  std::size_t done = 0;
  while (done < bytes) {
    const std::size_t n = std::min(kChunk, bytes - done);
    in.read(reinterpret_cast<char*>(dst + done), static_cast<std::streamsize>(n));
    const auto got = static_cast<std::size_t>(in.gcount());
    done += got;
    if (got != n) {
      throw InputError(path + ": truncated data: expected " + std::to_string(bytes) +
                       " bytes at offset " + std::to_string(offset) + ", file has " +
                       std::to_string(done));
    }
    reportProgress(control, static_cast<double>(done) / static_cast<double>(bytes));
  }
}

std::vector<std::uint8_t> readWholeFile(const std::string& path) {
  requireRegularFile(path, "volume");
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path + ": cannot open file");
  }
  in.seekg(0, std::ios::end);
  const auto size = static_cast<std::size_t>(in.tellg());
  in.seekg(0);
  std::vector<std::uint8_t> data(size);
  in.read(reinterpret_cast<char*>(data.data()), static_cast<std::streamsize>(size));
  return data;
}

void inflateInto(const std::string& path, const std::vector<std::uint8_t>& compressed,
                 std::size_t expected, std::vector<std::uint8_t>& out, LoadControl* control,
                 const char* kind) {
  std::size_t given = 0;
  // zlib counts input in 32 bits: hand it over in slices.
  inflateFrom(
      path, compressed.size(),
      [&]() -> std::pair<const std::uint8_t*, std::size_t> {
        const std::size_t n = std::min(compressed.size() - given, std::size_t{1} << 30);
        const std::uint8_t* p = compressed.data() + given;
        given += n;
        return {p, n};
      },
      expected, out, control, kind);
}

void inflateFileInto(const std::string& path, std::ifstream& in, std::size_t offset,
                     std::size_t compressedBytes, std::size_t expected,
                     std::vector<std::uint8_t>& out, LoadControl* control, const char* kind) {
  in.clear();
  in.seekg(static_cast<std::streamoff>(offset));
  std::vector<std::uint8_t> buffer(std::min(compressedBytes, std::size_t{4} << 20));
  std::size_t left = compressedBytes;
  inflateFrom(
      path, compressedBytes,
      [&]() -> std::pair<const std::uint8_t*, std::size_t> {
        const std::size_t n = std::min(left, buffer.size());
        if (n == 0) {
          return {nullptr, 0};
        }
        in.read(reinterpret_cast<char*>(buffer.data()), static_cast<std::streamsize>(n));
        const auto got = static_cast<std::size_t>(std::max<std::streamsize>(in.gcount(), 0));
        left = got < n ? 0 : left - got;
        return {buffer.data(), got};
      },
      expected, out, control, kind);
}

void inflateFrom(const std::string& path, std::size_t compressedBytes, const CompressedChunks& next,
                 std::size_t expected, std::vector<std::uint8_t>& out, LoadControl* control,
                 const char* kind) {
  z_stream zs{};
  if (inflateInit2(&zs, 15 + 32) != Z_OK) {  // 15 + 32: accept gzip and zlib headers
    throw InputError(path + ": cannot initialise zlib");
  }
  // Input arrives in chunks from `next`, so a file's compressed bytes are never held whole.
  auto refill = [&] {
    if (zs.avail_in == 0) {
      const auto [p, n] = next();
      zs.next_in = const_cast<Bytef*>(p);
      zs.avail_in = static_cast<uInt>(n);
    }
    return zs.avail_in > 0;
  };
  // Inflate in chunks of output (zlib counts in 32 bits; volumes can be larger) so progress is
  // reported and a cancel is seen. The output grows as data arrives, never to what the header
  // claims before the stream has shown it holds that much (a 98-byte file may claim 4 GiB). The
  // room is reserved once, bounded by deflate's largest ratio (1032:1), so that it grows in place
  // and the voxels are never copied.
  constexpr std::size_t kChunk = std::size_t{16} << 20;
  out.clear();
  const double bound = static_cast<double>(compressedBytes) * 1032.0 + 65536.0;
  out.reserve(bound < static_cast<double>(expected) ? static_cast<std::size_t>(bound) : expected);
  std::size_t produced = 0;
  int rc = Z_OK;
  auto finish = [&] { inflateEnd(&zs); };
  refill();
  // A gzip file may hold several members; keep inflating until the output is full.
  while (produced < expected) {
    if (produced == out.size()) {
      out.resize(std::min(expected, produced + kChunk));
    }
    const std::size_t n = std::min(kChunk, out.size() - produced);
    zs.next_out = out.data() + produced;
    zs.avail_out = static_cast<uInt>(n);
    refill();
    rc = inflate(&zs, Z_NO_FLUSH);
    produced += n - zs.avail_out;
    try {
      reportProgress(control, static_cast<double>(produced) / static_cast<double>(expected));
    } catch (const LoadCancelled&) {
      finish();
      throw;
    }
    if (rc == Z_STREAM_END) {
      if (!refill() || produced == expected) {
        break;
      }
      inflateReset(&zs);
      continue;
    }
    if (rc != Z_OK) {
      break;
    }
  }
  // The output is full: let zlib read the member's trailer, so its checksum (CRC-32 for gzip,
  // Adler-32 for zlib) is verified. Data beyond the claimed size is not used.
  if (produced == expected && rc == Z_OK) {
    std::uint8_t scratch[256];
    zs.next_out = scratch;
    zs.avail_out = sizeof scratch;
    refill();
    rc = inflate(&zs, Z_FINISH);
    if (rc == Z_BUF_ERROR && zs.avail_out == 0) {
      rc = Z_OK;  // more data than the header claims: stop at the claimed size
    } else if (rc == Z_BUF_ERROR) {
      finish();
      throw InputError(path + ": truncated " + kind + " data: the stream ends before its checksum");
    }
  }
  const std::string msg = zs.msg != nullptr ? zs.msg : "zlib error " + std::to_string(rc);
  finish();
  out.resize(produced);
  // Z_BUF_ERROR here means the input ran out before the output was full: a truncated stream.
  if (rc != Z_OK && rc != Z_STREAM_END && rc != Z_BUF_ERROR) {
    throw InputError(path + ": corrupt " + kind + " data (" + msg + ") after " +
                     std::to_string(produced) + " of " + std::to_string(expected) + " bytes");
  }
  if (produced != expected) {
    throw InputError(path + ": truncated " + kind + " data: " + std::to_string(produced) + " of " +
                     std::to_string(expected) + " bytes");
  }
}

bool readHeaderLine(std::istream& in, std::string& line, const std::string& path) {
  constexpr std::size_t kMaxLine = 64 * 1024;
  line.clear();
  std::istream::int_type c = 0;
  while ((c = in.get()) != std::istream::traits_type::eof()) {
    if (c == '\n') {
      return true;
    }
    if (line.size() == kMaxLine) {
      throw InputError(path + ": a header line longer than " + std::to_string(kMaxLine) +
                       " bytes: not a text header (binary data or a damaged file?)");
    }
    line.push_back(static_cast<char>(c));
  }
  return !line.empty();
}

void checkPngChunks(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char signature[8] = {};
  if (!in.read(reinterpret_cast<char*>(signature), sizeof signature)) {
    return;
  }
  const unsigned char png[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (!std::equal(std::begin(png), std::end(png), std::begin(signature))) {
    return;
  }
  std::error_code ec;
  const auto size = static_cast<std::uint64_t>(std::filesystem::file_size(path, ec));
  if (ec) {
    return;
  }
  std::uint64_t at = 8;
  unsigned char header[8] = {};
  while (at + 8 <= size && in.seekg(static_cast<std::streamoff>(at)) &&
         in.read(reinterpret_cast<char*>(header), sizeof header)) {
    const std::uint64_t length = (std::uint64_t{header[0]} << 24) |
                                 (std::uint64_t{header[1]} << 16) |
                                 (std::uint64_t{header[2]} << 8) | std::uint64_t{header[3]};
    const std::string type(reinterpret_cast<const char*>(header) + 4, 4);
    // Length, type, data, CRC: the chunk must end inside the file.
    if (at + 12 + length > size) {
      std::string printable;
      for (char c : type) {
        printable += (c >= 32 && c < 127) ? c : '?';
      }
      throw InputError(path + ": PNG chunk " + printable + " at byte " + std::to_string(at) +
                       " claims " + std::to_string(length) + " bytes, more than the file's " +
                       std::to_string(size));
    }
    if (type == "IEND") {
      return;
    }
    at += 12 + length;
  }
}

void checkPlausibleSize(const std::string& path, std::size_t bytes, const std::string& what) {
  std::string file = path;
  std::error_code ec;
  while (!file.empty() && !std::filesystem::is_regular_file(file, ec)) {
    const std::size_t space = file.rfind(' ');
    if (space == std::string::npos) {
      return;  // not a file we can measure
    }
    file.resize(space);
  }
  const auto size = std::filesystem::file_size(file, ec);
  if (ec) {
    return;
  }
  constexpr std::uintmax_t kMaxRatio = 4096;
  if (bytes > size * kMaxRatio + (std::uintmax_t{1} << 20)) {
    throw InputError(path + ": claims " + what + " (" + std::to_string(bytes) +
                     " bytes), more than its " + std::to_string(size) + " bytes can hold");
  }
}

double parseNumber(const std::string& path, const std::string& field, const std::string& text) {
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used != text.size() || !std::isfinite(v)) {
      throw std::invalid_argument(text);
    }
    return v;
  } catch (const std::exception&) {
    throw InputError(path + ": " + field + ": '" + text + "' is not a number");
  }
}

}  // namespace tfs::detail

namespace tfs {}  // namespace tfs
