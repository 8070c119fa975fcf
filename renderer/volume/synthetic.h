// The built-in synthetic volumes that tests, benchmarks and the CLI name as `synthetic:...`
// (docs/contract.md §4). No file I/O.
#pragma once

#include <string>

#include "renderer/volume/volume.h"

namespace tfs {

/// Builds `synthetic:marschner-lobb[:N]`, `synthetic:sphere[:N]`,
/// `synthetic:constant:NX,NY,NZ:V`, `synthetic:cells[:N[:C]]` or `synthetic:beating[:N[:T]]`.
/// Throws InputError on a malformed spec.
Volume makeSynthetic(const std::string& spec);
/// `synthetic:beating[:N[:T]]`: a time series of T (default 16) N^3 (default 64) uint16 steps, a
/// ventricle-like shell (1000) around a pool (300) over 0 that swells and thins over one beat;
/// every step spans 0 .. 1000. Step 0 is what makeSynthetic gives.
struct BeatingSpec {
  int n = 64;
  int steps = 16;
};
/// Throws InputError on a malformed spec.
BeatingSpec parseBeating(const std::string& spec);
Volume makeBeatingStep(const BeatingSpec& spec, int t);
/// `synthetic:cells:N:C`: an N^3 uint16 stack of C (1 to 4) fluorescence-like channels, as a
/// confocal microscope records cells: nuclei, membranes, filaments and vesicles over a dark floor
/// with noise. Deterministic.
Volume makeSyntheticCells(const std::string& spec, int n, int channels);

}  // namespace tfs
