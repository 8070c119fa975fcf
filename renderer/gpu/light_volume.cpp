// The light volume: a grid aligned with the light, one compute dispatch down its columns.
#include "renderer/gpu/light_volume.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace tfs {

LightGrid lightGridFor(const glm::dvec3& light, const glm::dvec3& lo, const glm::dvec3& hi,
                       double voxel, std::int64_t texels) {
  LightGrid g;
  const glm::dvec3 ew = glm::normalize(light);
  // u across the light and the box axis least along it, v across both.
  glm::dvec3 axis(1.0, 0.0, 0.0);
  if (std::abs(ew.y) < std::abs(ew.x) && std::abs(ew.y) <= std::abs(ew.z)) {
    axis = {0.0, 1.0, 0.0};
  } else if (std::abs(ew.z) < std::abs(ew.x) && std::abs(ew.z) < std::abs(ew.y)) {
    axis = {0.0, 0.0, 1.0};
  }
  const glm::dvec3 eu = glm::normalize(glm::cross(ew, axis));
  const glm::dvec3 ev = glm::cross(ew, eu);
  const std::array<glm::dvec3, 3> e{eu, ev, ew};
  glm::dvec3 rmin(1e300);
  glm::dvec3 rmax(-1e300);
  for (int c = 0; c < 8; ++c) {
    const glm::dvec3 p((c & 1) != 0 ? hi.x : lo.x, (c & 2) != 0 ? hi.y : lo.y,
                       (c & 4) != 0 ? hi.z : lo.z);
    for (int a = 0; a < 3; ++a) {
      rmin[a] = std::min(rmin[a], glm::dot(e[static_cast<std::size_t>(a)], p));
      rmax[a] = std::max(rmax[a], glm::dot(e[static_cast<std::size_t>(a)], p));
    }
  }
  const glm::dvec3 range = glm::max(rmax - rmin, glm::dvec3(1e-9));
  texels = std::max<std::int64_t>(texels, 8);
  double s = std::max(voxel, std::cbrt(range.x * range.y * range.z / static_cast<double>(texels)));
  auto count = [&](double size, int a) {
    return std::max(2, static_cast<int>(std::ceil(range[a] / size - 1e-9)));
  };
  while (std::int64_t{count(s, 0)} * count(s, 1) * count(s, 2) > texels) {
    s *= 1.01;
  }
  glm::dvec3 h(0.0);
  for (int a = 0; a < 3; ++a) {
    const auto ai = static_cast<std::size_t>(a);
    g.dims[ai] = count(s, a);
    h[a] = range[a] / g.dims[ai];
    const glm::dvec3 row = e[ai] / range[a];
    g.rows[ai] = {static_cast<float>(row.x), static_cast<float>(row.y), static_cast<float>(row.z),
                  static_cast<float>(-rmin[a] / range[a])};
  }
  g.stepU = eu * h.x;
  g.stepV = ev * h.y;
  g.stepW = ew * h.z;
  g.corner = eu * (rmin.x + 0.5 * h.x) + ev * (rmin.y + 0.5 * h.y) + ew * (rmin.z + 0.5 * h.z);
  g.texel = std::max({h.x, h.y, h.z});
  return g;
}

std::uint64_t LightVolume::bytesOnGpu() const {
  return texture_ ? std::uint64_t{2} * static_cast<std::uint64_t>(dims_[0]) *
                        static_cast<std::uint64_t>(dims_[1]) * static_cast<std::uint64_t>(dims_[2])
                  : 0;
}

bool LightVolume::update(const LightVolumeInputs& in, const LightGrid& grid, GLuint program) {
  if (valid_ && in == built_) {
    return false;
  }
  if (!texture_ || grid.dims != dims_) {
    texture_ = gl::createTexture(GL_TEXTURE_3D);
    // Half floats: T_L in [0, 1] to 3 digits, and down to 6e-8, which no pixel tells from 0.
    glTextureStorage3D(texture_.id(), 1, GL_R16F, grid.dims[0], grid.dims[1], grid.dims[2]);
    glTextureParameteri(texture_.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(texture_.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    for (const GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R}) {
      glTextureParameteri(texture_.id(), wrap, GL_CLAMP_TO_EDGE);
    }
    dims_ = grid.dims;
  }
  const double along = glm::length(grid.stepW);
  // A voxel apart, but no more than kMaxSamples a texel: a coarse grid (a preview's, a big
  // volume's) samples coarser rather than cost more.
  const int samples = std::clamp(
      static_cast<int>(std::ceil(along / static_cast<double>(in.voxel) - 1e-3)), 1, kMaxSamples);
  glUseProgram(program);
  glBindImageTexture(0, texture_.id(), 0, GL_TRUE, 0, GL_WRITE_ONLY, GL_R16F);
  glUniform4i(0, grid.dims[0], grid.dims[1], grid.dims[2], samples);
  const auto v3 = [](GLint at, const glm::dvec3& v) {
    glUniform3f(at, static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z));
  };
  v3(1, grid.stepU);
  v3(2, grid.stepV);
  v3(3, grid.stepW);
  v3(4, grid.corner);
  glDispatchCompute(static_cast<GLuint>((grid.dims[0] + 7) / 8),
                    static_cast<GLuint>((grid.dims[1] + 7) / 8), 1);
  // The render reads it through a sampler.
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
  glBindImageTexture(0, 0, 0, GL_TRUE, 0, GL_WRITE_ONLY, GL_R16F);
  built_ = in;
  valid_ = true;
  ++builds_;
  return true;
}

}  // namespace tfs
