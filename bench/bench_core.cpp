// Micro-benchmarks: TF baking (done on every TF edit), synthetic volume build, and one GPU frame.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "renderer/formats/volume/readers.h"
#include "renderer/formats/volume/volume_loader.h"
#include "renderer/gpu/headless_context.h"
#include "renderer/gpu/ray_caster.h"
#include "renderer/render/empty_space.h"
#include "renderer/render/ray_probe.h"
#include "renderer/render/slice.h"
#include "renderer/tf/preintegration.h"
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

// The 2D table (1024 values x 256 gradients) after a widget drag: the head CT's 2D preset
// (the CT skin surface triangle over the 1D bone curve) and the same with three more widgets.
static void BM_Bake2D(benchmark::State& state) {
  TransferFunction tf = TransferFunction::defaultRamp(-1024.0, 3071.0);
  tf.opacity = {{-1024.0, 0.0}, {220.0, 0.0}, {600.0, 0.5}, {3071.0, 0.8}};
  TfWidget skin;
  skin.shape = WidgetShape::Triangle;
  skin.c = -450.0;
  skin.w = 450.0;
  skin.g0 = 80.0;
  skin.g1 = 650.0;
  skin.alpha = 0.5;
  tf.widgets = {skin};
  if (state.range(0) != 0) {
    TfWidget r;
    r.v0 = 300.0;
    r.v1 = 2000.0;
    r.g0 = 0.0;
    r.g1 = 500.0;
    TfWidget g;
    g.shape = WidgetShape::Gaussian;
    g.cv = 100.0;
    g.cg = 300.0;
    g.sv = 200.0;
    g.sg = 100.0;
    tf.widgets.push_back(r);
    tf.widgets.push_back(g);
    tf.widgets.push_back(skin);
    tf.gradientOpacity = {{0.0, 0.2}, {400.0, 1.0}};
  }
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        tf.bake2D(1024, 256, -1024.0, 3071.0, 1757.0, {0.5, 1.0, true, true}, -1024.0, 3071.0));
  }
}
BENCHMARK(BM_Bake2D)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// The pre-integrated table after a TF edit: the 1D bake at 1024 entries and the 1024² table
// (associated; arg 1: non-associated).
static void BM_PreIntegrate1024(benchmark::State& state) {
  TransferFunction tf = TransferFunction::defaultRamp(0.0, 255.0);
  tf.gaussians = {{128.0, 2.0, 0.8}, {60.0, 1.0, 0.5}};
  const bool associated = state.range(0) == 0;
  for (auto _ : state) {
    const BakedTable raw =
        tf.bake(kPreIntegratedEntries, 0.0, 255.0, {0.5, 1.0, false, false}, 0.0, 255.0);
    benchmark::DoNotOptimize(preIntegrate(raw, 0.5, associated));
  }
}
BENCHMARK(BM_PreIntegrate1024)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

static void BM_MarschnerLobb128(benchmark::State& state) {
  for (auto _ : state) {
    benchmark::DoNotOptimize(makeSynthetic("synthetic:marschner-lobb:128"));
  }
}
BENCHMARK(BM_MarschnerLobb128)->Unit(benchmark::kMillisecond);

// The four-view layout's three slices of a volume the head CT's size (256 x 256 x 108, int16),
// remade as a TF drag remakes them (on the GUI's slice thread): the TF alone (Arg 0), and with a
// 4-label map's fill and outlines over it (Arg 1).
static void BM_ThreeSlicesHeadSize(benchmark::State& state) {
  Volume v;
  v.dims = {256, 256, 108};
  v.type = VoxelType::Int16;
  v.data.resize(v.byteSize());
  for (std::size_t i = 0; i < v.voxelCount(); ++i) {
    const auto x = static_cast<std::int16_t>(static_cast<int>((i * 2654435761u) % 4000u) - 1024);
    std::memcpy(v.data.data() + 2 * i, &x, 2);
  }
  v.updateRange();
  TransferFunction tf = TransferFunction::defaultRamp(v.range[0], v.range[1]);
  tf.gaussians = {{300.0, 200.0, 0.4}};
  LabelMap labels;
  labels.dims = v.dims;
  labels.ids.resize(v.voxelCount());
  for (std::size_t i = 0; i < labels.ids.size(); ++i) {
    labels.ids[i] = static_cast<std::uint16_t>(i / 65536 % 4);
  }
  labels.present = {0, 1, 2, 3};
  const LabelTable table = completeLabelTable({}, labels);
  SliceLook look;
  look.tf = &tf;
  if (state.range(0) == 1) {
    look.labels = &labels;
    look.labelTable = &table;
  }
  for (auto _ : state) {
    for (const SlicePlane p : {SlicePlane::Axial, SlicePlane::Coronal, SlicePlane::Sagittal}) {
      const SliceAxes axes = sliceAxes(v, p);
      benchmark::DoNotOptimize(renderSlice(v, axes, axes.count / 2, look));
    }
  }
}
BENCHMARK(BM_ThreeSlicesHeadSize)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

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

// The value ranges of a 512^3 volume's 64^3 blocks, random ones of 0..255 data, with an id as
// computeBlockRanges gives.
static BlockRanges randomRanges512() {
  BlockRanges ranges;
  ranges.blocks = {64, 64, 64};
  ranges.id = 1;
  const std::size_t n = 64u * 64u * 64u;
  ranges.min.resize(n);
  ranges.max.resize(n);
  std::uint32_t h = 12345;
  for (std::size_t i = 0; i < n; ++i) {
    h = h * 1664525u + 1013904223u;
    const float lo = static_cast<float>(h >> 24);
    ranges.min[i] = lo;
    ranges.max[i] = std::min(255.0f, lo + static_cast<float>((h >> 16) & 31u));
  }
  return ranges;
}

// Empty-space skipping after a TF edit: the occupancy of a 512^3 volume's 64^3 blocks from a new
// table, and the leaps from it, as RayCaster uploads them (the ranges are the volume's, computed
// once at load; here random ones of that count).
static void BM_BlockOccupancy512(benchmark::State& state) {
  const BlockRanges ranges = randomRanges512();
  TransferFunction tf = TransferFunction::defaultRamp(0.0, 255.0);
  tf.opacity = {{0.0, 0.0}, {100.0, 0.0}, {128.0, 0.5}, {150.0, 0.0}, {255.0, 0.0}};
  for (auto _ : state) {
    tf.markChanged();
    const BakedTable table = tf.bake(4096, 0.0, 255.0, {0.5, 1.0, true, true}, 0.0, 255.0);
    benchmark::DoNotOptimize(blockLeaps(blockOccupancy(ranges, table), ranges.blocks));
  }
}
BENCHMARK(BM_BlockOccupancy512)->Unit(benchmark::kMillisecond);

// A colour edit after that: the table baked anew, the same entries visible, so LeapCache keeps
// the leaps (what RayCaster and the ray probe do per TF change).
static void BM_LeapCacheColourEdit512(benchmark::State& state) {
  const BlockRanges ranges = randomRanges512();
  TransferFunction tf = TransferFunction::defaultRamp(0.0, 255.0);
  tf.opacity = {{0.0, 0.0}, {100.0, 0.0}, {128.0, 0.5}, {150.0, 0.0}, {255.0, 0.0}};
  LeapCache cache;
  double g = 0.0;
  for (auto _ : state) {
    g = g < 0.5 ? 0.9 : 0.1;
    tf.color = {{0.0, {1.0, g, 0.0}}, {255.0, {0.0, g, 1.0}}};
    tf.markChanged();
    const BakedTable table = tf.bake(4096, 0.0, 255.0, {0.5, 1.0, true, true}, 0.0, 255.0);
    benchmark::DoNotOptimize(cache.leaps(ranges, table));
  }
}
BENCHMARK(BM_LeapCacheColourEdit512)->Unit(benchmark::kMillisecond);

// The leaps' worst case: 64^3 blocks, all empty but one, so every erosion round runs.
static void BM_BlockLeaps512Sparse(benchmark::State& state) {
  const std::array<int, 3> blocks{64, 64, 64};
  std::vector<std::uint8_t> occupancy(64u * 64u * 64u, 0);
  occupancy[(32u * 64u + 32u) * 64u + 32u] = 1;
  for (auto _ : state) {
    benchmark::DoNotOptimize(blockLeaps(occupancy, blocks));
  }
}
BENCHMARK(BM_BlockLeaps512Sparse)->Unit(benchmark::kMillisecond);

// The block ranges themselves: one pass over every voxel, on the loading thread.
static void BM_BlockRanges256(benchmark::State& state) {
  static const Volume v = makeSynthetic("synthetic:marschner-lobb:256");
  for (auto _ : state) {
    benchmark::DoNotOptimize(computeBlockRanges(v));
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(v.byteSize()));
}
BENCHMARK(BM_BlockRanges256)->Unit(benchmark::kMillisecond);

// The ray inspector's probe of one pixel through Marschner-Lobb 128^3 at step 0.5 (arg 1: with
// the step-0.01 integral, as when the input settles; 0: without, as while dragging).
static void BM_ProbeRay(benchmark::State& state) {
  static const Volume v = makeSynthetic("synthetic:marschner-lobb:128");
  const TransferFunction tf = TransferFunction::defaultRamp(0.0, 255.0);
  ProbeRequest req{512, 512, 256, 256};
  req.integralStep = state.range(0) != 0 ? 0.01 : 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(probeRay(v, tf, RenderSettings{}, Camera{}, req, BlockRanges{}));
  }
}
BENCHMARK(BM_ProbeRay)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// A loader's throughput: a 64 MiB uint16 NRRD (raw encoding) read from the page cache.
static void BM_LoadNrrdRaw64MiB(benchmark::State& state) {
  const std::string path = std::filesystem::temp_directory_path() / "tfs_bench_volume.nrrd";
  const int n = 256;
  const int z = 512;
  {
    std::ofstream f(path, std::ios::binary);
    f << "NRRD0004\ntype: uint16\ndimension: 3\nsizes: " << n << " " << n << " " << z
      << "\nendian: little\nencoding: raw\n\n";
    std::vector<std::uint16_t> slice(static_cast<std::size_t>(n) * n);
    for (int k = 0; k < z; ++k) {
      for (std::size_t i = 0; i < slice.size(); ++i) {
        slice[i] = static_cast<std::uint16_t>((i * 7 + static_cast<std::size_t>(k) * 13) & 4095u);
      }
      f.write(reinterpret_cast<const char*>(slice.data()),
              static_cast<std::streamsize>(slice.size() * 2));
    }
  }
  std::int64_t bytes = 0;
  for (auto _ : state) {
    const Volume v = loadVolume(path);
    bytes += static_cast<std::int64_t>(v.byteSize());
    benchmark::DoNotOptimize(v.data.data());
  }
  state.SetBytesProcessed(bytes);
  std::filesystem::remove(path);
}
BENCHMARK(BM_LoadNrrdRaw64MiB)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
