// A core source (any renderer/ folder but gpu/) that includes the GPU layer: tests/CMakeLists.txt
// checks that cmake/CheckLayers.cmake refuses it, with no list of core files to forget it in.
#include "renderer/gpu/ray_caster.h"
