// The synthetic test volumes: the Marschner-Lobb signal, a sphere's signed distance, a constant.
#include "renderer/volume/synthetic.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

#include "renderer/core/error.h"
#include "renderer/core/text_util.h"

namespace tfs {
using detail::parseDouble;
using detail::parseLongLong;

namespace {

std::vector<std::string> splitColon(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == sep) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur.push_back(c);
    }
  }
  out.push_back(cur);
  return out;
}

int parseSize(const std::string& spec, const std::string& s) {
  long long n = 0;
  if (!parseLongLong(s, n) || n < 2 || n > 2048) {
    throw InputError(spec + ": size '" + s + "': expected an integer in [2, 2048]");
  }
  return static_cast<int>(n);
}

template <typename T>
void put(Volume& v, std::size_t index, T value) {
  std::memcpy(v.data.data() + index * sizeof(T), &value, sizeof(T));
}

}  // namespace

Volume makeSynthetic(const std::string& spec) {
  const auto parts = splitColon(spec, ':');
  if (parts.size() < 2 || parts[0] != "synthetic") {
    throw InputError(spec +
                     ": expected synthetic:marschner-lobb[:N], synthetic:sphere[:N], "
                     "synthetic:constant:NX,NY,NZ:V or synthetic:cells[:N[:C]]");
  }
  const std::string& kind = parts[1];
  if (kind == "cells") {
    if (parts.size() > 4) {
      throw InputError(spec + ": expected synthetic:cells[:N[:C]]");
    }
    long long channels = 3;
    if (parts.size() == 4 &&
        (!parseLongLong(parts[3], channels) || channels < 1 || channels > kMaxChannels)) {
      throw InputError(spec + ": channels '" + parts[3] + "': expected 1 to " +
                       std::to_string(kMaxChannels));
    }
    return makeSyntheticCells(spec, parts.size() >= 3 ? parseSize(spec, parts[2]) : 128,
                              static_cast<int>(channels));
  }
  Volume v;
  v.source = spec;
  if (kind == "marschner-lobb" || kind == "sphere") {
    if (parts.size() > 3) {
      throw InputError(spec + ": too many fields");
    }
    const int n = parts.size() == 3 ? parseSize(spec, parts[2]) : 64;
    v.dims = {n, n, n};
    const bool ml = kind == "marschner-lobb";
    v.type = ml ? VoxelType::UInt8 : VoxelType::Float32;
    v.data.resize(v.byteSize());
    constexpr double kFm = 6.0;
    constexpr double kAlpha = 0.25;
    constexpr double kPi = std::numbers::pi;
    for (int z = 0; z < n; ++z) {
      const double pz = -1.0 + 2.0 * z / (n - 1);
      for (int y = 0; y < n; ++y) {
        const double py = -1.0 + 2.0 * y / (n - 1);
        for (int x = 0; x < n; ++x) {
          const double px = -1.0 + 2.0 * x / (n - 1);
          const std::size_t index = (static_cast<std::size_t>(z) * n + y) * n + x;
          if (ml) {
            // Marschner & Lobb 1994: rho = (1 - sin(pi z / 2) + a (1 + rho_r(r))) / (2 (1 + a)).
            const double r = std::sqrt(px * px + py * py);
            const double rhoR = std::cos(2.0 * kPi * kFm * std::cos(kPi * r / 2.0));
            const double rho =
                (1.0 - std::sin(kPi * pz / 2.0) + kAlpha * (1.0 + rhoR)) / (2.0 * (1.0 + kAlpha));
            const double q = std::clamp(std::nearbyint(rho * 255.0), 0.0, 255.0);
            v.data[index] = static_cast<std::uint8_t>(q);
          } else {
            // Signed distance to the sphere of radius 0.5 (in the [-1,1]^3 box): negative inside.
            const double r = std::sqrt(px * px + py * py + pz * pz);
            put<float>(v, index, static_cast<float>(r - 0.5));
          }
        }
      }
    }
  } else if (kind == "constant") {
    if (parts.size() != 4) {
      throw InputError(spec + ": expected synthetic:constant:NX,NY,NZ:V");
    }
    const auto d = splitColon(parts[2], ',');
    if (d.size() != 3) {
      throw InputError(spec + ": dims '" + parts[2] + "': expected NX,NY,NZ");
    }
    for (int a = 0; a < 3; ++a) {
      long long n = 0;
      if (!parseLongLong(d[static_cast<std::size_t>(a)], n) || n < 1 || n > 2048) {
        throw InputError(spec + ": dims '" + parts[2] + "': expected integers in [1, 2048]");
      }
      v.dims[static_cast<std::size_t>(a)] = static_cast<int>(n);
    }
    double value = 0.0;
    if (!parseDouble(parts[3], value) || !std::isfinite(value)) {
      throw InputError(spec + ": value '" + parts[3] + "': expected a finite number");
    }
    v.type = VoxelType::Float32;
    // The loaders' limit (formats/volume kMaxVolumeBytes): checked before allocating.
    constexpr std::size_t kMaxBytes = std::size_t{16} << 30;
    if (v.byteSize() > kMaxBytes) {
      throw InputError(spec + ": " + std::to_string(v.byteSize() >> 20) +
                       " MiB of voxels is more than the 16384 MiB a volume may take");
    }
    v.data.resize(v.byteSize());
    for (std::size_t i = 0; i < v.voxelCount(); ++i) {
      put<float>(v, i, static_cast<float>(value));
    }
  } else {
    throw InputError(spec + ": unknown synthetic volume '" + kind +
                     "' (expected marschner-lobb, sphere, constant or cells)");
  }
  v.updateRange();
  return v;
}

}  // namespace tfs
