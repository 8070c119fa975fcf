// The ray probe's fates by name and its table as CSV; see ray_probe.h.
#include <cstdio>
#include <string>

#include "renderer/render/ray_probe.h"

namespace tfs {

const char* sampleFateName(SampleFate fate) {
  switch (fate) {
    case SampleFate::Composited:
      return "composited";
    case SampleFate::Skipped:
      return "skipped";
    case SampleFate::AfterTermination:
      return "after-termination";
  }
  return "?";
}

std::string probeCsv(const ProbeResult& result) {
  std::string out =
      "t,value,alpha,r,g,b,contribution_r,contribution_g,contribution_b,accumulated_r,"
      "accumulated_g,accumulated_b,accumulated_a,length,fate,light";
  // A physical mix: each channel's value, opacity and κ per voxel after the columns above.
  const std::size_t channels = result.samples.empty() ? 0 : result.samples[0].channels.size();
  for (std::size_t k = 0; k < channels; ++k) {
    out += ",value_" + std::to_string(k) + ",alpha_" + std::to_string(k) + ",kappa_" +
           std::to_string(k);
  }
  out += "\n";
  char line[512];
  for (const ProbeSample& s : result.samples) {
    std::snprintf(line, sizeof line,
                  "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%s,%.9g\n",
                  s.t, s.value, s.alpha, s.color.r, s.color.g, s.color.b, s.contribution.r,
                  s.contribution.g, s.contribution.b, s.accumulated.r, s.accumulated.g,
                  s.accumulated.b, s.accumulated.a, s.length, sampleFateName(s.fate), s.light);
    out += line;
    out.pop_back();
    for (std::size_t k = 0; k < channels; ++k) {
      const ProbeChannelSample c = k < s.channels.size() ? s.channels[k] : ProbeChannelSample{};
      std::snprintf(line, sizeof line, ",%.9g,%.9g,%.9g", c.value, c.alpha, c.kappa);
      out += line;
    }
    out += "\n";
  }
  std::snprintf(line, sizeof line, "# pixel %.9g,%.9g,%.9g,%.9g\n", result.pixel.r, result.pixel.g,
                result.pixel.b, result.pixel.a);
  out += line;
  if (result.integralStep > 0.0) {
    std::snprintf(line, sizeof line, "# integral %.9g,%.9g,%.9g,%.9g (step %g voxels)\n",
                  result.integral.r, result.integral.g, result.integral.b, result.integral.a,
                  result.integralStep);
    out += line;
  }
  return out;
}

}  // namespace tfs
