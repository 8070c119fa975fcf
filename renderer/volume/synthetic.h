// The built-in synthetic volumes that tests, benchmarks and the CLI name as `synthetic:...`
// (docs/contract.md §4). No file I/O.
#pragma once

#include <string>

#include "renderer/volume/volume.h"

namespace tfs {

/// Builds `synthetic:marschner-lobb[:N]`, `synthetic:sphere[:N]` or
/// `synthetic:constant:NX,NY,NZ:V`. Throws InputError on a malformed spec.
Volume makeSynthetic(const std::string& spec);

}  // namespace tfs
