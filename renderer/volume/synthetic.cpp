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

BeatingSpec parseBeating(const std::string& spec) {
  const auto parts = splitColon(spec, ':');
  if (parts.size() < 2 || parts.size() > 4 || parts[0] != "synthetic" || parts[1] != "beating") {
    throw InputError(spec + ": expected synthetic:beating[:N[:T]]");
  }
  BeatingSpec b;
  b.n = parts.size() >= 3 ? parseSize(spec, parts[2]) : 64;
  long long steps = 16;
  if (parts.size() == 4 && (!parseLongLong(parts[3], steps) || steps < 1 || steps > 100000)) {
    throw InputError(spec + ": steps '" + parts[3] + "': expected 1 to 100000");
  }
  b.steps = static_cast<int>(steps);
  return b;
}

Volume makeBeatingStep(const BeatingSpec& b, int t) {
  Volume v;
  const int n = b.n;
  v.source = "synthetic:beating:" + std::to_string(n) + ":" + std::to_string(b.steps) + " step " +
             std::to_string(t);
  v.dims = {n, n, n};
  v.type = VoxelType::UInt16;
  v.data.resize(v.byteSize());
  // One beat over the series: the wall's mid-radius swings about 0.45 of the half box.
  const double phase = 2.0 * std::numbers::pi * t / b.steps;
  const double r = 0.45 + 0.15 * std::sin(phase);
  const double wall = 0.1 + 0.03 * std::cos(phase);  // a thinner wall when stretched
  const double edge = 4.0 / std::max(n - 1, 1);      // two voxels of soft edge
  auto ramp = [edge](double d) { return std::clamp(d / edge + 0.5, 0.0, 1.0); };
  auto* out = reinterpret_cast<std::uint16_t*>(v.data.data());
  for (int z = 0; z < n; ++z) {
    const double pz = -1.0 + 2.0 * z / std::max(n - 1, 1);
    for (int y = 0; y < n; ++y) {
      const double py = -1.0 + 2.0 * y / std::max(n - 1, 1);
      for (int x = 0; x < n; ++x) {
        const double px = -1.0 + 2.0 * x / std::max(n - 1, 1);
        // A slightly flattened ventricle: z squeezed so that the beat reads in a side view.
        const double d = std::sqrt(px * px + py * py + 1.4 * pz * pz);
        const double shell = 1000.0 * ramp(wall - std::abs(d - r));
        const double pool = 300.0 * ramp(r - wall - d);
        out[(static_cast<std::size_t>(z) * n + y) * n + x] =
            static_cast<std::uint16_t>(std::nearbyint(std::max(shell, pool)));
      }
    }
  }
  v.updateRange();
  return v;
}

/// Step 0 of synthetic:beating, saying that it is one of a series.
Volume makeBeatingFirst(const std::string& spec) {
  const BeatingSpec b = parseBeating(spec);
  Volume v = makeBeatingStep(b, 0);
  v.source = spec;
  if (b.steps > 1) {
    v.warnings.push_back(spec + ": a time series of " + std::to_string(b.steps) +
                         " steps; showing step 0 (--time picks another)");
  }
  return v;
}

Volume makeSynthetic(const std::string& spec) {
  const auto parts = splitColon(spec, ':');
  if (parts.size() < 2 || parts[0] != "synthetic") {
    throw InputError(spec +
                     ": expected synthetic:marschner-lobb[:N], synthetic:sphere[:N], "
                     "synthetic:constant:NX,NY,NZ:V, synthetic:cells[:N[:C]] or "
                     "synthetic:beating[:N[:T]]");
  }
  const std::string& kind = parts[1];
  if (kind == "beating") {
    return makeBeatingFirst(spec);
  }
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
