// The baked TF tables read on the CPU exactly as the ray caster's linear textures read them
// (entry centres, clamp to edge): what the ray probe classifies with, so that its pixels are the
// GPU's. GL-free.
#pragma once

#include <array>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "renderer/tf/transfer_function.h"

namespace tfs {

/// The 1D table at data value `data`; 0 where it is not finite.
glm::dvec4 lookupTable(const BakedTable& table, double data);
/// The table over (value, gradient) at `data` and gradient magnitude `g` (per mm); 0 where either
/// is not finite.
glm::dvec4 lookupTable2D(const BakedTable2D& table, double data, double g);

/// The shader's uTableMap: table coordinate = (texture value * z) * x + y, that is
/// ((data - lo) / (hi - lo) * (n - 1) + 0.5) / n with data = texture value * a + b.
/// Float data spanning ~1e38 has a slope near 1e-38, below the smallest normal float, which a
/// GPU flushes to 0 (every sample would classify as the lowest value): the texture value is then
/// first scaled by z = 2^-64 (exact; values up to 3.4e38 stay normal), and the slope by 2^64.
glm::dvec3 tableMapping(const std::array<double, 2>& domain, double a, double b, int tableSize);

}  // namespace tfs
