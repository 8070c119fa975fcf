// The lean GPU benchmark that scripts/measure/gpu-bench carries to a lent machine: raw and
// synthetic volumes only, linked without the file-format libraries (OpenImageIO, GDCM, OpenVDB,
// nifticlib), so that it and the few libraries it needs fit in a small folder and run where
// nothing can be installed. It prints each figure and writes them all to one JSON file:
// frames per second at the asked size with shading off and on, the efficiency against the
// ceiling by the GPU's clock, and each sampling path's speed and its max |GPU - CPU reference|.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "renderer/core/error.h"
#include "renderer/core/resources.h"
#include "renderer/formats/tf/preset_io.h"
#include "renderer/formats/volume/readers.h"
#include "renderer/gpu/gl.h"
#include "renderer/gpu/headless_context.h"
#include "renderer/gpu/ray_caster.h"
#include "renderer/render/empty_space.h"
#include "renderer/volume/synthetic.h"
#include "tests/support/cpu_reference.h"

namespace tfs {
namespace {
using nlohmann::json;

struct Options {
  std::string json;
  int width = 1920;
  int height = 1080;
  int frames = 50;
  int warmup = 5;
  double step = 0.5;
  std::string raw;  ///< the head CT as raw voxels (optional)
  std::string rawName = "head CT";
  std::vector<int> rawDims;
  std::string rawType = "int16";
  std::vector<double> rawSpacing{1.0, 1.0, 1.0};
  double rawSlope = 1.0;
  double rawIntercept = 0.0;
  std::string rawTf = "ct-skin-bone.json";  ///< a built-in preset's name or a preset file
  double rawZoom = 1.25;
  int ml = 512;  ///< Marschner-Lobb edge; 0 leaves it out
};

double median(std::vector<double> v) {
  if (v.empty()) {
    return 0.0;
  }
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

TransferFunction presetNamed(const std::string& name) {
  const std::string_view embedded = resource(name);
  const json doc =
      json::parse(embedded.empty() ? std::string() : std::string(embedded), nullptr, false);
  if (!doc.is_discarded() && !embedded.empty()) {
    return presetFromJson(doc, name);
  }
  return loadPreset(name);
}

/// Median wall and GPU milliseconds of `frames` frames (after `warmup`), orbiting 1 degree each.
json timeFrames(RayCaster& caster, const TransferFunction& tf, const RenderSettings& s, Camera cam,
                const Options& o, const gl::OffscreenTarget& target) {
  const gl::Query timer = gl::createQuery(GL_TIME_ELAPSED);
  const Viewport vp{target.framebuffer(), 0, 0, o.width, o.height};
  std::vector<double> wall;
  std::vector<double> gpu;
  for (int i = 0; i < o.warmup + o.frames; ++i) {
    cam.azimuth += 1.0;
    const auto t0 = std::chrono::steady_clock::now();
    glBeginQuery(GL_TIME_ELAPSED, timer.id());
    caster.render(tf, s, cam, vp, false);
    glEndQuery(GL_TIME_ELAPSED);
    glFinish();
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    GLuint64 ns = 0;
    glGetQueryObjectui64v(timer.id(), GL_QUERY_RESULT, &ns);
    if (i >= o.warmup) {
      wall.push_back(ms);
      gpu.push_back(static_cast<double>(ns) * 1e-6);
    }
  }
  gl::checkErrors("gpu bench");
  const double w = median(wall);
  const double g = median(gpu);
  return {{"median_ms", w},
          {"gpu_median_ms", g},
          {"fps", 1000.0 / std::max(w, 1e-9)},
          {"gpu_fps", 1000.0 / std::max(g, 1e-9)}};
}

/// Largest |GPU - CPU reference| over every pixel and channel of a small render.
double maxErrorAgainstCpu(RayCaster& caster) {
  const Volume v = makeSynthetic("synthetic:marschner-lobb:24");
  const TransferFunction tf = presetNamed("marschner-lobb-band.json");
  RenderSettings s;
  s.earlyTermination = false;
  s.emptySpaceSkipping = false;
  const int n = 40;
  caster.setVolume(v, computeBlockRanges(v));
  gl::OffscreenTarget target(n, n);
  caster.render(tf, s, Camera{}, {target.framebuffer(), 0, 0, n, n}, false);
  const std::vector<float> gpu = target.readPixels();
  double worst = 0.0;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const ReferenceResult r = referencePixel(v, tf, s, Camera{}, n, n, i, j);
      for (int c = 0; c < 4; ++c) {
        const auto k = (static_cast<std::size_t>(j) * n + static_cast<std::size_t>(i)) * 4 +
                       static_cast<std::size_t>(c);
        worst = std::max(worst, std::abs(r.rgba[c] - static_cast<double>(gpu[k])));
      }
    }
  }
  return worst;
}

struct Case {
  std::string name;
  Volume volume;
  TransferFunction tf;
  Camera camera;
};

void say(const std::string& line) { std::cout << line << "\n" << std::flush; }

std::string figures(const json& r) {
  char text[200];
  std::snprintf(text, sizeof text, "median %.3f ms = %.0f fps (wall), GPU %.3f ms = %.0f fps",
                r["median_ms"].get<double>(), r["fps"].get<double>(),
                r["gpu_median_ms"].get<double>(), r["gpu_fps"].get<double>());
  return text;
}

/// Shading off and on, then the efficiency against the ceiling (skipping and termination off).
json benchCase(const Case& c, const Options& o, const gl::OffscreenTarget& target) {
  RayCaster caster;
  caster.setVolume(c.volume, computeBlockRanges(c.volume));
  RenderSettings s;
  s.step = o.step;
  json out = json::object();
  for (const bool shading : {false, true}) {
    s.shading = c.tf.shading.value_or(Shading{});
    s.shading.enabled = shading;
    json r = timeFrames(caster, c.tf, s, c.camera, o, target);
    say(c.name + ", shading " + (shading ? "on" : "off") + ": " + figures(r));
    out[shading ? "shading_on" : "shading_off"] = r;
  }
  s.shading.enabled = false;
  s.emptySpaceSkipping = false;
  s.earlyTermination = false;
  const json full = timeFrames(caster, c.tf, s, c.camera, o, target);
  caster.setCeilingMode(true);
  const json ceiling = timeFrames(caster, c.tf, s, c.camera, o, target);
  caster.setCeilingMode(false);
  const double eff =
      ceiling["gpu_median_ms"].get<double>() / std::max(full["gpu_median_ms"].get<double>(), 1e-9);
  char text[200];
  std::snprintf(text, sizeof text,
                "%s, skipping and termination off: efficiency %.2f by GPU time (ceiling %.3f / "
                "%.3f ms)",
                c.name.c_str(), eff, ceiling["gpu_median_ms"].get<double>(),
                full["gpu_median_ms"].get<double>());
  say(text);
  out["efficiency"] = {{"full", full}, {"ceiling", ceiling}, {"gpu_efficiency", eff}};
  return out;
}

std::vector<Case> cases(const Options& o) {
  std::vector<Case> list;
  if (!o.raw.empty()) {
    RawSpec spec;
    if (o.rawDims.size() != 3 || o.rawSpacing.size() != 3 ||
        !parseVoxelType(o.rawType, spec.type)) {
      throw InputError("--raw: needs --raw-dims X,Y,Z, --raw-type and --raw-spacing x,y,z");
    }
    spec.dims = {o.rawDims[0], o.rawDims[1], o.rawDims[2]};
    spec.spacing = {o.rawSpacing[0], o.rawSpacing[1], o.rawSpacing[2]};
    Case c{o.rawName, loadRaw(o.raw, spec), presetNamed(o.rawTf), Camera{}};
    c.volume.slope = o.rawSlope;
    c.volume.intercept = o.rawIntercept;
    c.volume.updateRange();
    c.camera.azimuth = 0.0;
    c.camera.elevation = 0.0;
    c.camera.zoom = o.rawZoom;
    list.push_back(std::move(c));
  }
  if (o.ml > 0) {
    const std::string spec = "synthetic:marschner-lobb:" + std::to_string(o.ml);
    list.push_back({"Marschner-Lobb " + std::to_string(o.ml) + "^3 uint8, band TF",
                    makeSynthetic(spec), presetNamed("marschner-lobb-band.json"), Camera{}});
  }
  return list;
}

void addOptions(CLI::App& cli, Options& o) {
  cli.add_option("--json", o.json, "Write every figure to this JSON file")->required();
  cli.add_option("--width", o.width, "Image width")->check(CLI::Range(1, 16384));
  cli.add_option("--height", o.height, "Image height")->check(CLI::Range(1, 16384));
  cli.add_option("--frames", o.frames, "Timed frames per row")->check(CLI::Range(1, 100000));
  cli.add_option("--warmup", o.warmup, "Frames before timing")->check(CLI::Range(0, 10000));
  cli.add_option("--step", o.step, "Sample step in voxels")->check(CLI::Range(0.01, 100.0));
  cli.add_option("--raw", o.raw, "A raw volume (the head CT), stored values");
  cli.add_option("--raw-name", o.rawName, "Its name in the output");
  cli.add_option("--raw-dims", o.rawDims, "X,Y,Z")->expected(3)->delimiter(',');
  cli.add_option("--raw-type", o.rawType, "uint8, int16, uint16 or float32");
  cli.add_option("--raw-spacing", o.rawSpacing, "x,y,z")->expected(3)->delimiter(',');
  cli.add_option("--raw-slope", o.rawSlope, "Data value = stored * slope + intercept");
  cli.add_option("--raw-intercept", o.rawIntercept, "Data value = stored * slope + intercept");
  cli.add_option("--raw-tf", o.rawTf, "A built-in preset's file name or a preset file");
  cli.add_option("--raw-zoom", o.rawZoom, "Camera zoom on the raw volume");
  cli.add_option("--ml", o.ml, "Marschner-Lobb edge (0: none)")->check(CLI::Range(0, 2048));
}

int run(const Options& o) {
  HeadlessContext context;
  const GlInfo info = queryGlInfo();
  say("GL: " + info.renderer + " | " + info.version);
  gl::checkTargetSize(o.width, o.height);
  gl::OffscreenTarget target(o.width, o.height);
  json out = {{"gl", {{"renderer", info.renderer}, {"version", info.version}}},
              {"size", {o.width, o.height}},
              {"step", o.step},
              {"frames", o.frames}};
  const std::vector<Case> list = cases(o);
  for (const Case& c : list) {
    out["cases"][c.name] = benchCase(c, o, target);
  }
  // Each sampling path: the shader's trilinear, and the texture unit (8-bit as a 16-bit copy).
  for (const char* path : {"shader", "unit"}) {
    setenv("TFS_TEXTURE_FILTERING", path, 1);
    RayCaster caster;
    const double err = maxErrorAgainstCpu(caster);
    json row = {{"max_abs_gpu_minus_cpu", err}};
    std::string line =
        std::string("sampling ") + path + ": max |GPU - CPU| = " + std::to_string(err);
    if (o.ml > 0) {
      const Case& ml = list.back();
      caster.setVolume(ml.volume, computeBlockRanges(ml.volume));
      RenderSettings s;
      s.step = o.step;
      row["timing"] = timeFrames(caster, ml.tf, s, ml.camera, o, target);
      line += "; " + ml.name + ", shading off: " + figures(row["timing"]);
    }
    say(line);
    out["sampling"][path] = row;
  }
  unsetenv("TFS_TEXTURE_FILTERING");
  std::ofstream(o.json) << out.dump(2) << "\n";
  say("wrote " + o.json);
  return 0;
}

}  // namespace
}  // namespace tfs

int main(int argc, char** argv) {
  try {
    tfs::Options o;
    CLI::App cli{"The lean GPU benchmark (scripts/measure/gpu-bench)"};
    tfs::addOptions(cli, o);
    CLI11_PARSE(cli, argc, argv);
    return tfs::run(o);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}
