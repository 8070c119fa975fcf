// Orientation phantoms shared by the render and slice tests: an 8³ uint8 volume, 0 except a 2³
// marker of 255 at one corner, and the corner nearest the patient's left-anterior-superior one.
#pragma once

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

namespace tfs::test {

/// The phantom's bytes (x fastest), the marker's corner voxel `corner` (each index 0 or 7).
inline std::string phantomBytes(glm::ivec3 corner) {
  constexpr int kN = 8;
  std::string data(kN * kN * kN, '\0');
  for (int dz = 0; dz < 2; ++dz) {
    for (int dy = 0; dy < 2; ++dy) {
      for (int dx = 0; dx < 2; ++dx) {
        const int x = corner.x == 0 ? dx : kN - 1 - dx;
        const int y = corner.y == 0 ? dy : kN - 1 - dy;
        const int z = corner.z == 0 ? dz : kN - 1 - dz;
        data[static_cast<std::size_t>((z * kN + y) * kN + x)] = static_cast<char>(255);
      }
    }
  }
  return data;
}

/// The corner voxel (each index 0 or 7) nearest the patient's left-anterior-superior corner for
/// voxel axes `dirs` (columns, LPS).
inline glm::ivec3 lasCorner(const glm::dmat3& dirs) {
  glm::ivec3 best{0};
  double bestScore = -1e30;
  for (int c = 0; c < 8; ++c) {
    const glm::ivec3 v{(c & 1) ? 7 : 0, (c & 2) ? 7 : 0, (c & 4) ? 7 : 0};
    const glm::dvec3 p = dirs * glm::dvec3(v);
    const double score = p.x - p.y + p.z;  // left (+x), anterior (-y), superior (+z) in LPS
    if (score > bestScore) {
      bestScore = score;
      best = v;
    }
  }
  return best;
}

inline void putShort(std::string& h, std::size_t at, short v) { std::memcpy(h.data() + at, &v, 2); }
inline void putFloat(std::string& h, std::size_t at, float v) { std::memcpy(h.data() + at, &v, 4); }

/// A NIfTI-1 file of the phantom; sform rows `srow` (RAS, mm) when `sform`, else an identity
/// qform.
inline std::filesystem::path writeNifti(const std::filesystem::path& file, bool sform,
                                        const glm::dmat3& ras) {
  std::string h(352, '\0');
  const int size = 348;
  std::memcpy(h.data(), &size, 4);
  putShort(h, 40, 3);
  for (int a = 0; a < 3; ++a) {
    putShort(h, 42 + 2 * static_cast<std::size_t>(a), 8);
  }
  for (int a = 3; a < 7; ++a) {
    putShort(h, 42 + 2 * static_cast<std::size_t>(a), 1);
  }
  putShort(h, 70, 2);  // DT_UINT8
  putShort(h, 72, 8);
  for (int a = 0; a < 4; ++a) {
    putFloat(h, 76 + 4 * static_cast<std::size_t>(a), 1.0f);  // pixdim (qfac 1)
  }
  putFloat(h, 108, 352.0f);
  if (sform) {
    putShort(h, 254, 1);
    for (int row = 0; row < 3; ++row) {
      for (int col = 0; col < 3; ++col) {
        putFloat(h, 280 + 16 * static_cast<std::size_t>(row) + 4 * static_cast<std::size_t>(col),
                 static_cast<float>(ras[col][row]));
      }
    }
  } else {
    putShort(h, 252, 1);  // quaternion 0,0,0: identity
  }
  std::memcpy(h.data() + 344, "n+1\0", 4);
  glm::dmat3 lps;
  for (int a = 0; a < 3; ++a) {
    lps[a] = ras[a] * glm::dvec3(-1, -1, 1);
  }
  std::ofstream(file, std::ios::binary) << h << phantomBytes(lasCorner(lps));
  return file;
}

}  // namespace tfs::test
