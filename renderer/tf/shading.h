// Blinn-Phong gradient shading terms: a render setting that a preset may carry (docs/contract.md
// §3, §4), so it lives with the transfer function and render_settings.h includes it; tf/ depends on
// nothing of render/.
#pragma once

namespace tfs {

struct Shading {
  bool enabled = false;
  double ambient = 0.3;
  double diffuse = 0.7;
  double specular = 0.3;
  double shininess = 32.0;
  bool operator==(const Shading&) const = default;
};

}  // namespace tfs
