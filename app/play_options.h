// `tfstudio bench --play`: playback of a series timed against a still step (docs/contract.md
// §13).
#pragma once

#include <string>

#include "app/render_options.h"

namespace tfs::app {

struct PlayBenchOptions {
  bool play = false;
  double rate = 0.0;              ///< steps a second; 0: the next step as soon as it is ready
  int playFrames = 0;             ///< frames played; 0: twice the steps
  std::string upload = "shared";  ///< shared (a second context's thread) or render (the frame's)
  double hostMiB = 0.0;           ///< the step cache's budget; 0: a quarter of the RAM
  bool recycle = true;            ///< fill the texture of the step last shown again (no allocation)
  int warmup = 3;
  int frames = 20;  ///< still frames timed
  std::string json;
};

/// Runs the playback benchmark; throws InputError on a volume that is not a series.
int runPlaybackBench(const RenderOptions& o, const PlayBenchOptions& p);

}  // namespace tfs::app
