// Prepares a scene for the VTK peer (scripts/measure/vtk_peer.py): writes the scene's volume as
// raw uint16 (value - range low, scaled into 0..65535 only when the range is wider), its TF as the
// peer's JSON (every knot, colour and opacity merged, x normalised over the converted range), and
// prints the peer's arguments for the same view: the eye and up directions in voxel axes (the peer
// knows no patient orientation), the step and opacity unit in world units. "mirror" is printed
// when the scene's display frame is a reflection of the voxel frame, so the peer's image must be
// flipped left to right to compare. A gradient-opacity curve goes along as "gradient_opacity"
// (widgets have no VTK counterpart here and are left out). Used by scripts/measure/compare-vtk-peer
// and bench-vs-vtk.
// Usage: tfs_peer_export SCENE OUTDIR
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "renderer/formats/scene/scene_io.h"
#include "renderer/formats/volume/volume_loader.h"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: tfs_peer_export SCENE OUTDIR\n";
    return 2;
  }
  try {
    const tfs::Scene scene = tfs::loadScene(argv[1]);
    const tfs::Volume v =
        tfs::loadVolume(tfs::resolveSceneVolume(scene.volume.path, argv[1]), scene.volume.raw);
    const tfs::TransferFunction tf =
        scene.tf ? *scene.tf : tfs::TransferFunction::defaultRamp(v.range[0], v.range[1]);
    const fs::path out(argv[2]);
    fs::create_directories(out);
    const double lo = v.range[0];
    const double span = std::max(v.range[1] - lo, 1e-12);
    const double scale = span > 65535.0 ? 65535.0 / span : 1.0;
    {
      std::vector<std::uint16_t> raw;
      raw.reserve(static_cast<std::size_t>(v.dims[0]) * v.dims[1] * v.dims[2]);
      for (int z = 0; z < v.dims[2]; ++z) {
        for (int y = 0; y < v.dims[1]; ++y) {
          for (int x = 0; x < v.dims[0]; ++x) {
            const double u = std::round((v.value(x, y, z) - lo) * scale);
            raw.push_back(static_cast<std::uint16_t>(std::clamp(u, 0.0, 65535.0)));
          }
        }
      }
      std::ofstream f(out / "volume.raw", std::ios::binary);
      f.write(reinterpret_cast<const char*>(raw.data()),
              static_cast<std::streamsize>(raw.size() * sizeof(std::uint16_t)));
    }
    // Every knot of both curves, in data units; the peer interpolates linearly between them.
    std::set<double> xs{v.range[0], v.range[1]};
    for (const auto& p : tf.color) {
      xs.insert(tf.toDataX(p.x, v.range[0], v.range[1]));
    }
    for (const auto& p : tf.opacity) {
      xs.insert(tf.toDataX(p.x, v.range[0], v.range[1]));
    }
    for (int i = 0; i <= 256; ++i) {  // Gaussians, if any, sampled
      xs.insert(v.range[0] + span * i / 256.0);
    }
    nlohmann::json points = nlohmann::json::array();
    const double hi = lo + span;
    for (const double x : xs) {
      if (x < lo || x > hi) {
        continue;
      }
      const glm::dvec4 c = tf.sample(tf.toTfX(x, v.range[0], v.range[1]));
      points.push_back({{"x", (x - lo) / span}, {"r", c.r}, {"g", c.g}, {"b", c.b}, {"a", c.a}});
    }
    nlohmann::json doc{{"points", points}, {"range", {0.0, span * scale}}};
    if (!tf.gradientOpacity.empty()) {
      // γ on VTK's gradient axis, for scripts/measure/vtk-gradient-peer (the peer itself reads
      // only "points"): VTK's gradient is the per-mm gradient of the values it holds (the data
      // times `scale`) times the mean spacing.
      const double meanSpacing = (v.spacing.x + v.spacing.y + v.spacing.z) / 3.0;
      nlohmann::json g = nlohmann::json::array();
      for (const auto& p : tf.gradientOpacity) {
        g.push_back({p.g * scale * meanSpacing, p.factor});
      }
      doc["gradient_opacity"] = g;
    }
    std::ofstream(out / "tf.json") << doc.dump(1);

    const double minSpacing = std::min({v.spacing.x, v.spacing.y, v.spacing.z});
    const double refStep = scene.settings.referenceStep.value_or(tf.referenceStep);
    const double az = glm::radians(scene.camera.azimuth);
    const double el = glm::radians(scene.camera.elevation);
    const glm::dvec3 eye(std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az));
    const glm::dvec3 up(-std::sin(el) * std::sin(az), std::cos(el), -std::sin(el) * std::cos(az));
    const glm::dmat3 toDisplay = v.boxToDisplay();
    const glm::dvec3 eyeVoxel = glm::transpose(toDisplay) * eye;
    const glm::dvec3 upVoxel = glm::transpose(toDisplay) * up;
    std::cout << "--raw " << (out / "volume.raw").string() << " --dims " << v.dims[0] << " "
              << v.dims[1] << " " << v.dims[2] << " --type uint16 --spacing " << v.spacing.x << " "
              << v.spacing.y << " " << v.spacing.z << " --tf " << (out / "tf.json").string()
              << " --tf-range 0 " << span * scale << " --opacity-unit-distance "
              << refStep * minSpacing << " --step " << scene.settings.step * minSpacing
              << " --view-dir " << eyeVoxel.x << " " << eyeVoxel.y << " " << eyeVoxel.z
              << " --view-up " << upVoxel.x << " " << upVoxel.y << " " << upVoxel.z << " --zoom "
              << scene.camera.zoom << " --background " << scene.settings.background.r << " "
              << scene.settings.background.g << " " << scene.settings.background.b
              << (scene.settings.shading.enabled ? " --shade" : "")
              << (scene.camera.projection == tfs::Projection::Orthographic ? " --parallel" : "")
              << (glm::determinant(toDisplay) < 0.0 ? " mirror" : "") << "\n";
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
