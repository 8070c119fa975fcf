// The ray inspector's plots, numbers and picking (ray_inspector.h).
#include "ui/ray_inspector.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "ui/tf_editor.h"

namespace tfs::ui {

float rayTToScreenX(const RayInspectorState& st, double t) {
  return st.valueMin.x +
         static_cast<float>(t / std::max(st.tSpan, 1e-12)) * (st.valueMax.x - st.valueMin.x);
}

double screenXToRayT(const RayInspectorState& st, float x) {
  return static_cast<double>((x - st.valueMin.x) / std::max(st.valueMax.x - st.valueMin.x, 1.0f)) *
         st.tSpan;
}

int nearestSample(const ProbeResult& probe, double t) {
  int best = -1;
  double bestD = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < probe.samples.size(); ++k) {
    const double d = std::abs(probe.samples[k].t - t);
    if (d < bestD) {
      bestD = d;
      best = static_cast<int>(k);
    }
  }
  return best;
}

namespace {

constexpr ImU32 kPlotBg = IM_COL32(24, 24, 28, 255);
constexpr ImU32 kFrame = IM_COL32(70, 70, 80, 255);
constexpr ImU32 kLabel = IM_COL32(200, 200, 210, 255);

ImU32 rgb(const glm::dvec3& c, float a = 1.0f) {
  const glm::dvec3 k = glm::clamp(c, 0.0, 1.0);
  return ImGui::ColorConvertFloat4ToU32(
      ImVec4(static_cast<float>(k.r), static_cast<float>(k.g), static_cast<float>(k.b), a));
}

/// One plot's rectangle and y range.
struct Plot {
  ImVec2 min;
  ImVec2 max;
  double lo = 0.0;
  double hi = 1.0;
  float y(double v) const {
    const double f = (v - lo) / std::max(hi - lo, 1e-300);
    return max.y - static_cast<float>(std::clamp(f, 0.0, 1.0)) * (max.y - min.y);
  }
};

/// Reserves a plot of `height` across the window, with the leaps and the termination marker
/// shared by every plot, and its label.
Plot beginPlot(const RayInspectorState& st, const ProbeResult& p, float height, const char* label,
               double lo, double hi) {
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const float width = std::max(st.valueMax.x - st.valueMin.x, 64.0f);
  Plot plot{ImVec2(st.valueMin.x, origin.y), ImVec2(st.valueMin.x + width, origin.y + height), lo,
            hi};
  ImGui::Dummy(ImVec2(ImGui::GetContentRegionAvail().x, height));
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(plot.min, plot.max, kPlotBg);
  for (const auto& leap : p.leaps) {
    const ProbeSample& a = p.samples[static_cast<std::size_t>(leap[0])];
    const ProbeSample& b = p.samples[static_cast<std::size_t>(leap[1])];
    dl->AddRectFilled(ImVec2(rayTToScreenX(st, a.t - 0.5 * a.length), plot.min.y),
                      ImVec2(rayTToScreenX(st, b.t + 0.5 * b.length), plot.max.y),
                      IM_COL32(60, 60, 90, 110));
  }
  if (p.terminatedAt >= 0) {
    const ProbeSample& s = p.samples[static_cast<std::size_t>(p.terminatedAt)];
    const float x = rayTToScreenX(st, s.t + 0.5 * s.length);
    dl->AddLine(ImVec2(x, plot.min.y), ImVec2(x, plot.max.y), IM_COL32(255, 90, 70, 230), 1.5f);
  }
  dl->AddRect(plot.min, plot.max, kFrame);
  dl->AddText(ImVec2(plot.min.x + 4, plot.min.y + 2), kLabel, label);
  return plot;
}

/// A polyline of f(sample) over the samples that pass `keep`.
template <typename F>
void plotLine(ImDrawList* dl, const RayInspectorState& st, const ProbeResult& p, const Plot& plot,
              F f, ImU32 colour, float thickness = 1.5f) {
  ImVec2 prev;
  bool have = false;
  for (const ProbeSample& s : p.samples) {
    const double v = f(s);
    if (!std::isfinite(v)) {
      have = false;
      continue;
    }
    const ImVec2 q(rayTToScreenX(st, s.t), plot.y(v));
    if (have) {
      dl->AddLine(prev, q, colour, thickness);
    }
    prev = q;
    have = true;
  }
}

/// A strip of per-sample colours under the last plot.
template <typename F>
void colourStrip(const RayInspectorState& st, const ProbeResult& p, float height, F colour) {
  const ImVec2 o = ImGui::GetCursorScreenPos();
  ImGui::Dummy(ImVec2(ImGui::GetContentRegionAvail().x, height));
  ImDrawList* dl = ImGui::GetWindowDrawList();
  for (const ProbeSample& s : p.samples) {
    dl->AddRectFilled(ImVec2(rayTToScreenX(st, s.t - 0.5 * s.length), o.y),
                      ImVec2(rayTToScreenX(st, s.t + 0.5 * s.length) + 0.5f, o.y + height),
                      colour(s));
  }
}

/// The value plot's button this frame.
struct PlotButton {
  bool activated;
  bool active;
  bool released;
};

/// A click asks for a bump at the hovered value; a drag selects the values along a stretch.
void handleGestures(RayInspectorState& st, const ProbeResult& p, PlotButton button, double tMouse,
                    RayInspectorActions& act) {
  const bool activated = button.activated;
  const bool active = button.active;
  const bool released = button.released;
  if (activated) {
    st.dragFromT = tMouse;
    st.selecting = false;
  }
  if (active) {
    st.dragToT = tMouse;
    st.selecting |= ImGui::IsMouseDragging(ImGuiMouseButton_Left, 3.0f);
  }
  if (released) {
    if (!st.selecting) {
      if (st.hoverValue) {
        Bump b;
        b.shape = st.shape == 1 ? BumpShape::Tent : BumpShape::Gaussian;
        b.centre = *st.hoverValue;
        b.width = st.bumpWidth;
        b.height = st.bumpHeight;
        b.color = glm::dvec3(st.bumpColor[0], st.bumpColor[1], st.bumpColor[2]);
        act.addBump = b;
      }
    } else {
      const double a = std::min(st.dragFromT, st.dragToT);
      const double b = std::max(st.dragFromT, st.dragToT);
      double vlo = std::numeric_limits<double>::infinity();
      double vhi = -vlo;
      for (const ProbeSample& s : p.samples) {
        // Every sample whose segment the stretch touches.
        const bool touched = s.t + 0.5 * s.length >= a && s.t - 0.5 * s.length <= b;
        if (touched && std::isfinite(s.value)) {
          vlo = std::min(vlo, s.value);
          vhi = std::max(vhi, s.value);
        }
      }
      if (vhi >= vlo) {
        st.selection = std::array<double, 2>{vlo, vhi};
      }
    }
    st.selecting = false;
  }
}

/// The value plot with its TF reference (a strip along the value axis and a tint per sample by
/// the TF's opacity), the hover marker and the selection; handles the picking gestures.
void valuePlot(RayInspectorState& st, const RayInspectorInput& in, RayInspectorActions& act) {
  const ProbeResult& p = *in.probe;
  const TransferFunction& tf = *in.tf;
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (const ProbeSample& s : p.samples) {
    if (std::isfinite(s.value)) {
      lo = std::min(lo, s.value);
      hi = std::max(hi, s.value);
    }
  }
  if (!(hi >= lo)) {
    lo = in.rangeLo;
    hi = in.rangeHi;
  }
  const double pad = hi > lo ? 0.05 * (hi - lo) : 1.0;
  lo -= pad;
  hi += pad;
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  constexpr float kStrip = 12.0f;
  const float height = 120.0f * st.plotScale;
  st.valueMin = ImVec2(origin.x + kStrip + 2.0f, origin.y);
  st.valueMax = ImVec2(origin.x + ImGui::GetContentRegionAvail().x, origin.y + height);
  ImGui::SetCursorScreenPos(st.valueMin);
  ImGui::InvisibleButton("ray-value-plot", ImVec2(st.valueMax.x - st.valueMin.x, height));
  const bool hovered = ImGui::IsItemHovered();
  const bool activated = ImGui::IsItemActivated();
  const bool active = ImGui::IsItemActive();
  const bool released = ImGui::IsItemDeactivated();
  ImGui::SetCursorScreenPos(origin);
  const Plot plot = beginPlot(st, p, height, "value along the ray, TF opacity behind", lo, hi);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  // The TF along the value axis: its colour, as opaque as its opacity.
  for (float y = plot.min.y; y < plot.max.y; y += 1.0f) {
    const double v = hi - (y - plot.min.y) / (plot.max.y - plot.min.y) * (hi - lo);
    const double x = tf.toTfX(v, in.rangeLo, in.rangeHi);
    dl->AddLine(ImVec2(origin.x, y + 0.5f), ImVec2(origin.x + kStrip, y + 0.5f),
                rgb(tf.sampleColor(x), static_cast<float>(std::sqrt(tf.sampleOpacity(x)))));
  }
  for (const ProbeSample& s : p.samples) {
    if (s.tfAlpha > 0.0) {
      dl->AddRectFilled(ImVec2(rayTToScreenX(st, s.t - 0.5 * s.length), plot.min.y),
                        ImVec2(rayTToScreenX(st, s.t + 0.5 * s.length) + 0.5f, plot.max.y),
                        rgb(s.tfColor, 0.15f + 0.5f * static_cast<float>(std::sqrt(s.tfAlpha))));
    }
  }
  if (st.selection) {
    dl->AddRectFilled(ImVec2(plot.min.x, plot.y((*st.selection)[1])),
                      ImVec2(plot.max.x, plot.y((*st.selection)[0])), IM_COL32(255, 210, 60, 50));
  }
  plotLine(
      dl, st, p, plot, [](const ProbeSample& s) { return s.value; }, IM_COL32(245, 245, 245, 255));
  char text[64];
  std::snprintf(text, sizeof text, "%.4g", hi - pad);
  dl->AddText(ImVec2(plot.max.x - ImGui::CalcTextSize(text).x - 4,
                     plot.min.y + ImGui::GetTextLineHeight() + 2),
              kLabel, text);
  std::snprintf(text, sizeof text, "%.4g", lo + pad);
  dl->AddText(ImVec2(plot.max.x - ImGui::CalcTextSize(text).x - 4,
                     plot.max.y - ImGui::GetTextLineHeight() - 2),
              kLabel, text);

  const ImGuiIO& io = ImGui::GetIO();
  const double tMouse = std::clamp(screenXToRayT(st, io.MousePos.x), 0.0, st.tSpan);
  const int k = nearestSample(p, tMouse);
  if ((hovered || active) && k >= 0 &&
      std::isfinite(p.samples[static_cast<std::size_t>(k)].value)) {
    const ProbeSample& s = p.samples[static_cast<std::size_t>(k)];
    st.hoverValue = s.value;
    const float x = rayTToScreenX(st, s.t);
    dl->AddLine(ImVec2(x, plot.min.y), ImVec2(x, plot.max.y), IM_COL32(120, 200, 255, 200));
    dl->AddCircleFilled(ImVec2(x, plot.y(s.value)), 3.5f, IM_COL32(120, 200, 255, 255));
    ImGui::SetTooltip(
        "value %.6g at %.2f voxels (opacity %.4f)\nclick: add a bump at this value\n"
        "drag: select the values along a stretch",
        s.value, s.t, s.tfAlpha);
  }
  handleGestures(st, p, {activated, active, released}, tMouse, act);
  if (st.selecting) {
    dl->AddRectFilled(ImVec2(rayTToScreenX(st, std::min(st.dragFromT, st.dragToT)), plot.min.y),
                      ImVec2(rayTToScreenX(st, std::max(st.dragFromT, st.dragToT)), plot.max.y),
                      IM_COL32(255, 210, 60, 60));
  }
}

/// Per-sample opacity and colour, each sample's share of the pixel, and the accumulation.
/// Each sample's gradient magnitude g, what a 2D TF classifies by (docs/contract.md §6); a click
/// asks for a triangle at the nearest sample's (v, g).
void gradientPlot(RayInspectorState& st, const RayInspectorInput& in, RayInspectorActions& act) {
  const ProbeResult& p = *in.probe;
  double gMax = 1e-9;
  for (const ProbeSample& s : p.samples) {
    if (std::isfinite(s.gradient)) {
      gMax = std::max(gMax, s.gradient);
    }
  }
  char label[128];
  std::snprintf(label, sizeof label, "gradient g per mm (0 .. %.4g); click: a 2D triangle there",
                gMax);
  const Plot plot = beginPlot(st, p, 44.0f * st.plotScale, label, 0.0, gMax);
  st.gradientMin = plot.min;
  st.gradientMax = plot.max;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  plotLine(
      dl, st, p, plot, [](const ProbeSample& s) { return s.gradient; },
      IM_COL32(120, 220, 140, 255));
  const ImVec2 m = ImGui::GetIO().MousePos;
  const bool over =
      m.x >= plot.min.x && m.x <= plot.max.x && m.y >= plot.min.y && m.y <= plot.max.y;
  if (over && ImGui::IsWindowHovered()) {
    const int k = nearestSample(p, screenXToRayT(st, m.x));
    if (k >= 0) {
      const ProbeSample& s = p.samples[static_cast<std::size_t>(k)];
      ImGui::SetTooltip("v = %.5g, g = %.4g per mm\nclick: a triangle over this boundary", s.value,
                        s.gradient);
      if (ImGui::IsMouseClicked(ImGuiMouseButton_Left) && std::isfinite(s.value) &&
          std::isfinite(s.gradient)) {
        act.addTriangle = std::array<double, 2>{s.value, s.gradient};
      }
    }
  }
}

/// Each sample's transmittance toward the light, T_L (docs/contract.md §7), 0 .. 1.
void lightPlot(const RayInspectorState& st, const RayInspectorInput& in) {
  const ProbeResult& p = *in.probe;
  const Plot plot =
      beginPlot(st, p, 36.0f * st.plotScale, "light reaching each sample, T_L (0 .. 1)", 0.0, 1.0);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  plotLine(
      dl, st, p, plot, [](const ProbeSample& s) { return s.light; }, IM_COL32(255, 220, 110, 255));
  const ImVec2 m = ImGui::GetIO().MousePos;
  if (m.x >= plot.min.x && m.x <= plot.max.x && m.y >= plot.min.y && m.y <= plot.max.y &&
      ImGui::IsWindowHovered()) {
    const int k = nearestSample(p, screenXToRayT(st, m.x));
    if (k >= 0) {
      const ProbeSample& s = p.samples[static_cast<std::size_t>(k)];
      ImGui::SetTooltip("T_L = %.4f at %.2f voxels%s", s.light, s.t,
                        s.alpha > 0.0 ? "" : " (transparent: not lit)");
    }
  }
}

/// A physical mix (docs/contract.md §11): each channel's κ_k per voxel along the ray, in the
/// channel's colour; the tooltip gives every channel's value, Ã_k and κ_k at the hovered sample.
void channelPlot(const RayInspectorState& st, const RayInspectorInput& in) {
  const ProbeResult& p = *in.probe;
  const std::size_t count = p.samples.front().channels.size();
  double top = 0.0;
  std::vector<glm::dvec3> colour(count, glm::dvec3(1.0));
  std::vector<bool> named(count, false);
  for (const ProbeSample& s : p.samples) {
    for (std::size_t k = 0; k < count && k < s.channels.size(); ++k) {
      top = std::max(top, s.channels[k].kappa);
      if (!named[k] && s.channels[k].alpha > 0.0) {
        colour[k] = s.channels[k].color;
        named[k] = true;
      }
    }
  }
  char label[96];
  std::snprintf(label, sizeof label, "kappa of each of %zu channels, per voxel (0 .. %.3g)", count,
                top);
  const Plot plot = beginPlot(st, p, 48.0f * st.plotScale, label, 0.0, std::max(top, 1e-12));
  ImDrawList* dl = ImGui::GetWindowDrawList();
  for (std::size_t k = 0; k < count; ++k) {
    plotLine(
        dl, st, p, plot,
        [k](const ProbeSample& s) { return k < s.channels.size() ? s.channels[k].kappa : 0.0; },
        rgb(colour[k]));
  }
  const ImVec2 m = ImGui::GetIO().MousePos;
  if (m.x >= plot.min.x && m.x <= plot.max.x && m.y >= plot.min.y && m.y <= plot.max.y &&
      ImGui::IsWindowHovered()) {
    const int i = nearestSample(p, screenXToRayT(st, m.x));
    if (i >= 0) {
      std::string text;
      const ProbeSample& s = p.samples[static_cast<std::size_t>(i)];
      for (std::size_t k = 0; k < s.channels.size(); ++k) {
        const ProbeChannelSample& c = s.channels[k];
        char line[128];
        std::snprintf(line, sizeof line, "%schannel %zu: value %.5g, alpha %.4f, kappa %.4g",
                      k > 0 ? "\n" : "", k, c.value, c.alpha, c.kappa);
        text += line;
      }
      ImGui::SetTooltip("%s", text.c_str());
    }
  }
}

void samplePlots(const RayInspectorState& st, const RayInspectorInput& in) {
  const ProbeResult& p = *in.probe;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  double aMax = 1e-6;
  double cMax = 1e-9;
  for (const ProbeSample& s : p.samples) {
    aMax = std::max(aMax, s.alpha);
    cMax = std::max({cMax, s.contribution.r, s.contribution.g, s.contribution.b});
  }
  char label[96];
  std::snprintf(label, sizeof label, "opacity per sample (0 .. %.3g), colour below", aMax);
  const float scale = st.plotScale;
  const Plot alpha = beginPlot(st, p, 56.0f * scale, label, 0.0, aMax);
  plotLine(
      dl, st, p, alpha, [](const ProbeSample& s) { return s.alpha; }, IM_COL32(250, 250, 250, 255));
  colourStrip(st, p, 10.0f, [&](const ProbeSample& s) {
    return rgb(in.mip ? s.color : s.tfColor, s.fate == SampleFate::Composited ? 1.0f : 0.3f);
  });
  if (!in.mip) {
    std::snprintf(label, sizeof label, "adds to the pixel, (1 - A') C_i (0 .. %.3g)", cMax);
    const Plot add = beginPlot(st, p, 56.0f * scale, label, 0.0, cMax);
    plotLine(
        dl, st, p, add, [](const ProbeSample& s) { return s.contribution.r; },
        IM_COL32(255, 80, 80, 230));
    plotLine(
        dl, st, p, add, [](const ProbeSample& s) { return s.contribution.g; },
        IM_COL32(80, 230, 80, 230));
    plotLine(
        dl, st, p, add, [](const ProbeSample& s) { return s.contribution.b; },
        IM_COL32(100, 140, 255, 230));
  }
  const char* accLabel = in.mip           ? "the largest value's classification so far"
                         : in.backToFront ? "accumulated from the back: A' (white), 1 - A' (grey)"
                                          : "accumulated A' (white), transmittance 1 - A' (grey)";
  const Plot acc = beginPlot(st, p, 64.0f * scale, accLabel, 0.0, 1.0);
  plotLine(
      dl, st, p, acc, [](const ProbeSample& s) { return s.accumulated.a; },
      IM_COL32(250, 250, 250, 255));
  plotLine(
      dl, st, p, acc, [](const ProbeSample& s) { return 1.0 - s.accumulated.a; },
      IM_COL32(150, 150, 150, 255));
  colourStrip(st, p, 10.0f, [](const ProbeSample& s) { return rgb(glm::dvec3(s.accumulated)); });
  // The shared x axis.
  const ImVec2 o = ImGui::GetCursorScreenPos();
  const float right = o.x + ImGui::GetContentRegionAvail().x;
  const double step = std::max(1e-9, niceStep(std::max(st.tSpan, 1e-9), 5));
  for (double t = 0.0; t <= st.tSpan + 1e-9; t += step) {
    char tick[32];
    std::snprintf(tick, sizeof tick, "%g", t);
    const float x = rayTToScreenX(st, t);
    const float w = ImGui::CalcTextSize(tick).x;
    dl->AddLine(ImVec2(x, o.y), ImVec2(x, o.y + 4), kLabel);
    // Centred on the tick, kept within the panel: the end labels stay whole.
    dl->AddText(ImVec2(std::clamp(x - 0.5f * w, o.x, std::max(o.x, right - w)), o.y + 4), kLabel,
                tick);
  }
  ImGui::Dummy(ImVec2(1, ImGui::GetTextLineHeight() + 6));
  ImGui::PushTextWrapPos(0.0f);  // wrapped at the panel's edge, never cut
  ImGui::TextDisabled("distance from the ray's entry (voxels); shaded: skipped; red: stopped");
  ImGui::PopTextWrapPos();
}

void pixelRow(const char* label, const glm::dvec4& c) {
  ImGui::ColorButton(
      label,
      ImVec4(static_cast<float>(c.r), static_cast<float>(c.g), static_cast<float>(c.b), 1.0f),
      ImGuiColorEditFlags_NoTooltip, ImVec2(14, 14));
  ImGui::SameLine();
  ImGui::Text("%-18s %.5f %.5f %.5f  A %.5f", label, c.r, c.g, c.b, c.a);
}

double maxDiff(const glm::dvec4& a, const glm::dvec4& b) {
  double d = 0.0;
  for (int c = 0; c < 4; ++c) {
    d = std::max(d, std::abs(a[c] - b[c]));
  }
  return d;
}

/// The pixel from the GPU, from this model on the CPU, their difference, and the fine integral.
void numbers(const RayInspectorInput& in) {
  const ProbeResult& p = *in.probe;
  int composited = 0;
  for (const ProbeSample& s : p.samples) {
    composited += s.fate == SampleFate::Composited ? 1 : 0;
  }
  ImGui::Text("pixel %d, %d: %zu samples at step %g over %.2f voxels, %d composited", in.pixelX,
              in.pixelY, p.samples.size(), p.stepVoxels, p.lengthVoxels, composited);
  if (p.terminatedAt >= 0) {
    ImGui::Text("early termination after sample %d (t = %.2f)", p.terminatedAt,
                p.samples[static_cast<std::size_t>(p.terminatedAt)].t);
  }
  if (in.gpuPixel) {
    pixelRow("GPU (read back)", *in.gpuPixel);
  } else {
    ImGui::TextDisabled("GPU (read back): %s", in.gpuNote);
  }
  pixelRow("CPU (this model)", p.pixel);
  if (in.gpuPixel) {
    ImGui::Text("|GPU - CPU| max   %.2e", maxDiff(*in.gpuPixel, p.pixel));
  }
  if (p.integralStep > 0.0) {
    char label[48];
    std::snprintf(label, sizeof label, "integral (step %g)", p.integralStep);
    pixelRow(label, p.integral);
    ImGui::Text("|model - integral| max %.2e", maxDiff(p.pixel, p.integral));
    tooltip(
        "The same ray integrated at a fine step with the exact TF, opacity correction and "
        "associated colours: how far this step and these switches are from the integral");
  } else if (!in.mip) {
    ImGui::TextDisabled("integral (step 0.01): when the input settles");
  }
  ImGui::TextDisabled("probe %.2f ms", in.probeMs);
}

void controls(RayInspectorState& st, RayInspectorInput const& in, RayInspectorActions& act) {
  ImGui::Checkbox("Hold the ray", &st.holdRay);
  tooltip("Keep this ray while the camera moves: it is drawn as a line in the view");
  ImGui::SameLine();
  if (ImGui::Button("Export CSV...")) {
    act.exportCsv = true;
  }
  ImGui::SameLine();
  if (ImGui::Button("Close")) {
    act.close = true;
  }
  const char* shapes[] = {"Gaussian", "tent"};
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6.0f);
  ImGui::Combo("##shape", &st.shape, shapes, 2);
  tooltip("What a click on the value plot adds at the value under the cursor");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 5.0f);
  const float span = static_cast<float>(in.rangeHi - in.rangeLo);
  ImGui::DragFloat("width", &st.bumpWidth, std::max(span, 1e-6f) * 0.002f, 0.0f, span, "%.4g");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 4.0f);
  ImGui::SliderFloat("alpha", &st.bumpHeight, 0.0f, 1.0f, "%.2f");
  ImGui::SameLine();
  ImGui::ColorEdit3("##colour", st.bumpColor, ImGuiColorEditFlags_NoInputs);
  tooltip("The colour a click on the value plot gives that value");
  if (st.selection) {
    ImGui::Text("selected values %.5g .. %.5g", (*st.selection)[0], (*st.selection)[1]);
    ImGui::SameLine();
    if (ImGui::SmallButton("clear")) {
      st.selection.reset();
    }
  }
}

}  // namespace

RayInspectorActions drawRayInspector(RayInspectorState& st, const RayInspectorInput& in) {
  RayInspectorActions act;
  st.hoverValue.reset();
  if (in.probe != nullptr &&
      (st.bumpWidth <= 0.0f || st.widthRange[0] != in.rangeLo || st.widthRange[1] != in.rangeHi)) {
    // A new volume: the default width is 2% of its range.
    st.bumpWidth = static_cast<float>(std::max(0.02 * (in.rangeHi - in.rangeLo), 1e-6));
    st.widthRange = {in.rangeLo, in.rangeHi};
  }
  controls(st, in, act);
  if (in.probe == nullptr || in.tf == nullptr) {
    ImGui::TextDisabled("Ctrl+click the volume to pin a pixel");
    return act;
  }
  if (!in.probe->hit || in.probe->samples.empty()) {
    ImGui::Text("pixel %d, %d: the ray misses the volume", in.pixelX, in.pixelY);
    return act;
  }
  if (in.preIntegrated) {
    ImGui::TextDisabled("pre-integrated: each sample is a segment, at its front and its value");
  }
  st.tSpan = std::max(in.probe->lengthVoxels, 1e-9);
  // Plot heights (about 350 pixels at scale 1) fitted to what the panel has left for them after
  // the axis and the numbers below.
  const float line = ImGui::GetTextLineHeightWithSpacing();
  st.plotScale = std::clamp((ImGui::GetContentRegionAvail().y - 9.0f * line) / 350.0f, 0.55f, 1.6f);
  valuePlot(st, in, act);
  gradientPlot(st, in, act);
  if (in.shadows) {
    lightPlot(st, in);
  }
  if (!in.probe->samples.front().channels.empty()) {
    channelPlot(st, in);
  }
  samplePlots(st, in);
  ImGui::Separator();
  ImGui::PushTextWrapPos(0.0f);
  numbers(in);
  ImGui::PopTextWrapPos();
  return act;
}

}  // namespace tfs::ui
