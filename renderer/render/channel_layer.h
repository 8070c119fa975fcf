// One channel of a multi-channel render (docs/model.md, Channels): which channel of the volume,
// its transfer function and whether it shows. GL-free: the CLI and the GUI build lists of them.
#pragma once

#include "renderer/tf/transfer_function.h"

namespace tfs {

struct ChannelLayer {
  int channel = 0;
  const TransferFunction* tf = nullptr;
  bool visible = true;
};

}  // namespace tfs
