// Micro-benchmarks: TF baking (done on every TF edit), synthetic volume build, and one GPU frame.
#include <benchmark/benchmark.h>

#include <memory>

#include "renderer/formats/volume/readers.h"
#include "renderer/gl/headless_context.h"
#include "renderer/render/ray_caster.h"
#include "renderer/volume/synthetic.h"

using namespace tfs;

static void BM_Bake4096(benchmark::State& state) {
  TransferFunction tf = TransferFunction::defaultRamp(0.0, 255.0);
  tf.gaussians = {{128.0, 10.0, 0.4}};
  for (auto _ : state) {
    benchmark::DoNotOptimize(tf.bake(4096, 0.0, 255.0, {0.5, 1.0, true, true}, 0.0, 255.0));
  }
}
BENCHMARK(BM_Bake4096);

static void BM_MarschnerLobb128(benchmark::State& state) {
  for (auto _ : state) {
    benchmark::DoNotOptimize(makeSynthetic("synthetic:marschner-lobb:128"));
  }
}
BENCHMARK(BM_MarschnerLobb128)->Unit(benchmark::kMillisecond);

static void BM_GpuFrame256(benchmark::State& state) {
  HeadlessContext context;
  RayCaster caster;
  const Volume v = makeSynthetic("synthetic:marschner-lobb:64");
  caster.setVolume(v);
  const TransferFunction tf = TransferFunction::defaultRamp(v.range[0], v.range[1]);
  gl::OffscreenTarget target(256, 256);
  RenderSettings s;
  Camera c;
  for (auto _ : state) {
    c.azimuth += 1.0;
    caster.render(tf, s, c, {target.framebuffer(), 0, 0, 256, 256});
    glFinish();
  }
}
BENCHMARK(BM_GpuFrame256)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
