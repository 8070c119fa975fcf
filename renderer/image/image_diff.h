// Differences of two rendered images, for the compare view and tests. No GL.
#pragma once

#include <glm/vec3.hpp>

#include <vector>

namespace tfs {

/// Difference of two RGBA images of the same size (max over RGB channels per pixel).
struct DiffStats {
  double maxAbs = 0.0;
  double meanAbs = 0.0;
};

/// The heat map's colour at t in [0, 1]: black -> red -> yellow -> white (also the legend's).
glm::vec3 heatColour(double t);

/// Computes the per-pixel max |a - b| over RGB; writes a heat map (black -> red -> yellow -> white,
/// full scale at `scale`) as RGBA floats into `heat` when it is non-null. Throws Error when the
/// images differ in size (a difference of misaligned pixels would mean nothing).
DiffStats diffImages(const std::vector<float>& a, const std::vector<float>& b, double scale,
                     std::vector<float>* heat);

}  // namespace tfs
