// The built-in synthetic volumes that tests, benchmarks and the CLI name as `synthetic:...`
// (docs/contract.md §4). No file I/O.
#pragma once

#include <string>

#include "renderer/volume/volume.h"

namespace tfs {

/// Builds `synthetic:marschner-lobb[:N]`, `synthetic:sphere[:N]`,
/// `synthetic:constant:NX,NY,NZ:V` or `synthetic:cells[:N[:C]]`. Throws InputError on a
/// malformed spec.
Volume makeSynthetic(const std::string& spec);
/// `synthetic:cells:N:C`: an N^3 uint16 stack of C (1 to 4) fluorescence-like channels, as a
/// confocal microscope records cells: nuclei, membranes, filaments and vesicles over a dark floor
/// with noise. Deterministic.
Volume makeSyntheticCells(const std::string& spec, int n, int channels);

}  // namespace tfs
