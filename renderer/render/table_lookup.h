// The baked TF tables read on the CPU exactly as the ray caster's linear textures read them
// (entry centres, clamp to edge): what the ray probe classifies with, so that its pixels are the
// GPU's. GL-free.
#pragma once

#include <glm/vec4.hpp>

#include "renderer/tf/transfer_function.h"

namespace tfs {

/// The 1D table at data value `data`; 0 where it is not finite.
glm::dvec4 lookupTable(const BakedTable& table, double data);
/// The table over (value, gradient) at `data` and gradient magnitude `g` (per mm); 0 where either
/// is not finite.
glm::dvec4 lookupTable2D(const BakedTable2D& table, double data, double g);

}  // namespace tfs
