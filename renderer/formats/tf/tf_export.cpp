// Export of a TF to other tools: ParaView colour-map JSON and ImageVis3D .1dt.
#include <algorithm>
#include <sstream>

#include <nlohmann/json.hpp>

#include "renderer/core/error.h"
#include "renderer/core/text_util.h"
#include "renderer/formats/tf/preset_io.h"
#include "renderer/formats/tf/tf_formats.h"

namespace tfs {
using nlohmann::json;

std::string exportParaViewJson(const TransferFunction& tf, double lo, double hi) {
  json rgb = json::array();
  for (const auto& c : tf.color) {
    rgb.insert(rgb.end(), {tf.toDataX(c.x, lo, hi), c.rgb.r, c.rgb.g, c.rgb.b});
  }
  json pts = json::array();
  std::vector<double> xs;
  for (const auto& o : tf.opacity) {
    xs.push_back(o.x);
  }
  if (!tf.gaussians.empty()) {
    // Gaussians have no ParaView equivalent: sample the summed curve densely.
    const double a = std::min(tf.opacity.front().x, tf.color.front().x);
    const double b = std::max(tf.opacity.back().x, tf.color.back().x);
    for (int i = 0; i <= 256; ++i) {
      xs.push_back(a + (b - a) * i / 256.0);
    }
    std::sort(xs.begin(), xs.end());
    xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  }
  for (double x : xs) {
    pts.insert(pts.end(), {tf.toDataX(x, lo, hi), tf.sampleOpacity(x), 0.5, 0.0});
  }
  json m = {{"Name", detail::jsonSafe(tf.name)},
            {"ColorSpace", "RGB"},
            {"RGBPoints", rgb},
            {"Points", pts},
            {"tfstudio.referenceStep", tf.referenceStep}};
  return json::array({m}).dump(2) + "\n";
}

std::string export1dt(const TransferFunction& tf, int n, double lo, double hi) {
  std::ostringstream out;
  out.precision(9);
  n = std::max(n, 2);
  out << n << "\n";
  for (int i = 0; i < n; ++i) {
    const double v = lo + (hi - lo) * i / (n - 1);
    const double x = tf.toTfX(v, lo, hi);
    const glm::dvec4 s = tf.sample(x);
    out << s.r << " " << s.g << " " << s.b << " " << s.a << "\n";
  }
  return out.str();
}

void exportTransferFunction(const TransferFunction& tf, const std::string& path, double lo,
                            double hi) {
  const std::string ext = detail::lowerExtension(path);
  if (ext == ".1dt") {
    writeFileAtomically(path, export1dt(tf, 256, lo, hi));
  } else if (ext == ".json") {
    writeFileAtomically(path, exportParaViewJson(tf, lo, hi));
  } else {
    throw InputError(path + ": export formats are .json (ParaView) and .1dt (ImageVis3D)");
  }
}

}  // namespace tfs
