// Render settings, compare and camera panels.
#include "ui/settings_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <variant>

#include "renderer/render/setting_fields.h"
#include "ui/tf_editor.h"

namespace tfs::ui {

namespace {
void section(const char* title) {
  ImGui::Spacing();
  ImGui::Separator();
  ImGui::TextDisabled("%s", title);
}

bool checkbox(const char* label, bool& value, const char* tip) {
  const bool c = ImGui::Checkbox(label, &value);
  tooltip(tip);
  return c;
}

const char* tipOf(const FieldInfo& f) { return *f.tip != '\0' ? f.tip : f.help; }

/// A switch of the field table as a checkbox, with the table's label and tooltip (or `tip`);
/// greyed, its tooltip saying why, where the other settings leave it without effect.
bool fieldCheckbox(RenderSettings& s, const char* name, const char* tip = nullptr) {
  const auto& f = renderField(name);
  const char* idle = inactiveReason(s, name);
  bool on = std::get<bool>(f.get(s));
  ImGui::BeginDisabled(idle != nullptr);
  const bool changed =
      checkbox(f.label, on, idle != nullptr ? idle : (tip != nullptr ? tip : tipOf(f)));
  ImGui::EndDisabled();
  if (changed) {
    f.set(s, on);
  }
  return changed;
}

/// A number of the field table as a slider over the table's slider span (a typed value is kept
/// within the field's range); greyed where it has no effect, as fieldCheckbox.
bool fieldSlider(RenderSettings& s, const char* name, const char* format,
                 const char* label = nullptr) {
  const auto& f = renderField(name);
  const char* idle = inactiveReason(s, name);
  float v = static_cast<float>(std::get<double>(f.get(s)));
  ImGui::BeginDisabled(idle != nullptr);
  const bool changed =
      ImGui::SliderFloat(label != nullptr ? label : f.label, &v, static_cast<float>(f.slider.lo),
                         static_cast<float>(f.slider.hi), format,
                         f.logarithmic ? ImGuiSliderFlags_Logarithmic : ImGuiSliderFlags_None);
  ImGui::EndDisabled();
  tooltip(idle != nullptr ? idle : tipOf(f));
  if (changed && f.range.contains(v)) {
    f.set(s, static_cast<double>(v));
    return true;
  }
  return false;
}

/// The Blinn-Phong section of the render settings.
bool drawShading(RenderSettings& s) {
  bool changed = false;
  section(s.mode == RenderMode::MaximumIntensity ? "Shading (not used by MIP)" : "Shading");
  changed |= fieldCheckbox(s, "render.shading.enabled");
  changed |= fieldSlider(s, "render.shading.ambient", "%.3f");
  changed |= fieldSlider(s, "render.shading.diffuse", "%.3f");
  changed |= fieldSlider(s, "render.shading.specular", "%.3f");
  changed |= fieldSlider(s, "render.shading.shininess", "%.0f");
  return changed;
}

/// The light's direction: in the camera frame (it turns with the view) or fixed in the scene.
bool drawLightDirection(RenderSettings& s) {
  const char* idle = inactiveReason(s, "render.shadows.light");
  Light& light = s.shadows.light;
  bool changed = false;
  ImGui::BeginDisabled(idle != nullptr);
  int frame = light.frame == LightFrame::Camera ? 0 : 1;
  const bool turned = ImGui::RadioButton("Light from the camera", &frame, 0);
  tooltip(idle != nullptr ? idle
                          : "The light turns with the view: azimuth and elevation from the line "
                            "of sight (0, 0 is the headlight)");
  const bool fixed = ImGui::RadioButton("Light fixed in the scene", &frame, 1);
  tooltip(idle != nullptr ? idle
                          : "The light stays put as the view turns: a direction toward it in "
                            "the display frame (x right, y up, z toward the first view)");
  if (turned && light.frame != LightFrame::Camera) {
    light = {LightFrame::Camera, {30.0, 30.0, 0.0}};
    changed = true;
  }
  if (fixed && light.frame != LightFrame::World) {
    light = {LightFrame::World, {1.0, 1.0, 1.0}};
    changed = true;
  }
  if (light.frame == LightFrame::Camera) {
    float az = static_cast<float>(light.value.x);
    float el = static_cast<float>(light.value.y);
    if (ImGui::SliderFloat("Light azimuth", &az, -180.0f, 180.0f, "%.0f deg")) {
      light.value.x = az;
      changed = true;
    }
    tooltip(idle != nullptr ? idle : "Degrees to the right of the line of sight");
    if (ImGui::SliderFloat("Light elevation", &el, -90.0f, 90.0f, "%.0f deg")) {
      light.value.y = el;
      changed = true;
    }
    tooltip(idle != nullptr ? idle : "Degrees above the line of sight");
  } else {
    float v[3] = {static_cast<float>(light.value.x), static_cast<float>(light.value.y),
                  static_cast<float>(light.value.z)};
    if (ImGui::DragFloat3("Toward the light", v, 0.01f, -1.0f, 1.0f, "%.2f") &&
        (v[0] != 0.0f || v[1] != 0.0f || v[2] != 0.0f)) {
      light.value = {v[0], v[1], v[2]};
      changed = true;
    }
    tooltip(idle != nullptr ? idle : "A vector toward the light, display frame");
  }
  ImGui::EndDisabled();
  return changed;
}

/// Shadows and single scattering (docs/contract.md §7).
bool drawShadows(RenderSettings& s) {
  bool changed = false;
  section(s.mode == RenderMode::MaximumIntensity ? "Light (not used by MIP)" : "Light");
  changed |= fieldCheckbox(s, "render.shadows.enabled");
  bool exact = s.shadows.mode == ShadowMode::Exact;
  const char* modeIdle = inactiveReason(s, "render.shadows.mode");
  ImGui::BeginDisabled(modeIdle != nullptr);
  if (checkbox("Exact shadows (slow)", exact,
               modeIdle != nullptr ? modeIdle : tipOf(renderField("render.shadows.mode")))) {
    s.shadows.mode = exact ? ShadowMode::Exact : ShadowMode::Volume;
    changed = true;
  }
  ImGui::EndDisabled();
  // Narrower sliders: this section's labels are the panel's longest.
  ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x * 0.58f);
  changed |= drawLightDirection(s);
  changed |= fieldSlider(s, "render.shadows.ambient", "%.2f");
  changed |= fieldSlider(s, "render.shadows.anisotropy", "%.2f");
  ImGui::PopItemWidth();
  if (s.shadows.enabled && s.classification == Classification::PreIntegrated &&
      s.mode == RenderMode::Composite) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(ImVec4(1.0f, 0.55f, 0.4f, 1.0f),
                       "Shadows take post-classification: untick pre-integration to render them");
    ImGui::PopTextWrapPos();
  }
  return changed;
}

/// Post-classification or pre-integrated. There is no 2D pre-integration: with a 2D TF the switch
/// can only be turned off (the renderer refuses the pair, and says so, rather than render
/// something else).
bool drawClassificationSwitch(RenderSettings& s, const TransferFunction& tf) {
  bool changed = false;
  bool preIntegrated = s.classification == Classification::PreIntegrated;
  const char* classIdle = inactiveReason(s, "render.classification");
  if (classIdle == nullptr && tf.usesGradient() && !preIntegrated) {
    classIdle =
        "Pre-integration has no table over value and gradient: this TF classifies by "
        "gradient (its widgets or gradient opacity)";
  }
  ImGui::BeginDisabled(classIdle != nullptr);
  const auto& classification = renderField("render.classification");
  changed |= checkbox("Pre-integrated classification", preIntegrated,
                      classIdle != nullptr ? classIdle : tipOf(classification));
  ImGui::EndDisabled();
  s.classification = preIntegrated ? Classification::PreIntegrated : Classification::Post;
  if (preIntegrated && tf.usesGradient()) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(ImVec4(1.0f, 0.55f, 0.4f, 1.0f),
                       "Pre-integration does not take this TF's gradient widgets: untick it to "
                       "render the TF");
    ImGui::PopTextWrapPos();
  }
  return changed;
}
}  // namespace

bool drawRenderSettings(RenderSettings& s, TransferFunction& tf) {
  bool changed = false;
  int mode = s.mode == RenderMode::Composite ? 0 : 1;
  ImGui::TextUnformatted("Mode");
  ImGui::SameLine();
  changed |= ImGui::RadioButton("Emission-absorption", &mode, 0);
  tooltip("Composite along the ray with the emission-absorption model (docs/contract.md §1)");
  ImGui::SameLine();
  changed |= ImGui::RadioButton("MIP", &mode, 1);
  tooltip(
      "Maximum intensity projection: the TF's colour and opacity at the largest value on each ray");
  s.mode = mode == 0 ? RenderMode::Composite : RenderMode::MaximumIntensity;

  changed |= fieldSlider(s, "render.step", "%.3f");

  const bool mip = s.mode == RenderMode::MaximumIntensity;
  // The reason stands in the section's title: a line that came and went would move the panel.
  section(mip ? "Optical model (not used by MIP: no compositing)" : "Optical model");
  changed |= fieldCheckbox(s, "render.associated");
  ImGui::SameLine();
  if (!s.associated && !mip) {
    ImGui::TextColored(ImVec4(1.0f, 0.55f, 0.3f, 1.0f), "(physically wrong)");
  } else {
    ImGui::NewLine();
  }
  const char* orderIdle = inactiveReason(s, "render.compositing");
  int order = s.compositing == Compositing::FrontToBack ? 0 : 1;
  ImGui::BeginDisabled(orderIdle != nullptr);
  changed |= ImGui::RadioButton("Front-to-back", &order, 0);
  tooltip(orderIdle != nullptr
              ? orderIdle
              : "C' += (1 - A') C_i, A' += (1 - A') A_i, starting at the eye; allows early "
                "termination");
  ImGui::SameLine();
  changed |= ImGui::RadioButton("Back-to-front", &order, 1);
  tooltip(orderIdle != nullptr
              ? orderIdle
              : "C' = C_i + (1 - A_i) C', starting at the back; the same image without early "
                "termination");
  ImGui::EndDisabled();
  s.compositing = order == 0 ? Compositing::FrontToBack : Compositing::BackToFront;

  changed |= fieldCheckbox(s, "render.earlyTermination",
                           "Stop marching when the accumulated opacity reaches the threshold; the "
                           "colour left out is at most (1 - threshold) per channel.");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6.0f);
  changed |= fieldSlider(s, "render.ertThreshold", "%.3f", "##ert");

  changed |= fieldCheckbox(s, "render.opacityCorrection");
  const char* refIdle = inactiveReason(s, "render.referenceStep");
  float ref = static_cast<float>(s.referenceStep.value_or(tf.referenceStep));
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 8.0f);
  ImGui::BeginDisabled(refIdle != nullptr);
  const NumberRange& refSpan = renderField("render.referenceStep").slider;
  if (ImGui::SliderFloat("Reference step", &ref, static_cast<float>(refSpan.lo),
                         static_cast<float>(refSpan.hi), "%.3f", ImGuiSliderFlags_Logarithmic)) {
    tf.referenceStep = ref;
    tf.markChanged();
    s.referenceStep.reset();
    changed = true;
  }
  ImGui::EndDisabled();
  tooltip(refIdle != nullptr
              ? refIdle
              : "The step (voxels) at which the TF's opacities are defined; saved with the preset");

  section("Sampling");
  changed |= drawClassificationSwitch(s, tf);
  changed |= fieldCheckbox(s, "render.jitter");
  changed |= fieldCheckbox(s, "render.exactFiltering");
  changed |= fieldCheckbox(s, "render.emptySpaceSkipping");

  changed |= drawShading(s);
  changed |= drawShadows(s);

  float bg[3] = {static_cast<float>(s.background.r), static_cast<float>(s.background.g),
                 static_cast<float>(s.background.b)};
  if (ImGui::ColorEdit3("Background", bg)) {
    s.background = {bg[0], bg[1], bg[2]};
    changed = true;
  }
  tooltip("Composited behind the volume: RGB = C' + (1 - A') background");
  return changed;
}

bool drawCompare(CompareState& c, const CompareFigures& figures) {
  bool changed = false;
  changed |= ImGui::Checkbox("Compare view", &c.enabled);
  tooltip("Split the view: left half with these settings, right half with one switch flipped");
  ImGui::BeginDisabled(!c.enabled);
  ImGui::SetNextItemWidth(-1.0f);
  if (ImGui::BeginCombo("##what", compareLabel(c.what))) {
    for (const auto& choice : compareChoices()) {
      if (ImGui::Selectable(choice.label, choice.what == c.what)) {
        c.what = choice.what;
        changed = true;
      }
    }
    ImGui::EndCombo();
  }
  tooltip("Left | right");
  changed |= ImGui::Checkbox("Difference heat map", &c.heatmap);
  tooltip("Show max |left - right| over RGB per pixel instead of the split image");
  if (c.heatmap) {
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 8.0f);
    changed |= ImGui::SliderFloat("Full scale", &c.heatScale, 1e-4f, 1.0f, "%.4f",
                                  ImGuiSliderFlags_Logarithmic);
    tooltip("The difference shown as white");
  } else {
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 8.0f);
    ImGui::SliderFloat("Split", &c.split, 0.05f, 0.95f, "%.2f");
    tooltip("Where the two halves meet");
  }
  if (c.enabled && figures.valid) {
    ImGui::Text("largest %.3g, mean %.3g%s", figures.stats.maxAbs, figures.stats.meanAbs,
                figures.fromPreview ? "  (preview)" : "");
    tooltip(
        "Over the view's pixels: per pixel the largest of |left - right| over R, G and B "
        "(colour values 0..1, so 1 is black against white); the largest such difference "
        "and their mean. (preview): measured on the reduced-resolution preview. Early "
        "termination leaves out at most (1 - threshold) x the brightest colour behind: 1 - T "
        "per channel while colours stay within 0..1, more with shading, whose specular term "
        "can raise a colour above 1");
  } else if (c.enabled) {
    ImGui::TextDisabled("difference: rendering...");
  }
  ImGui::EndDisabled();
  return changed;
}

bool drawCamera(Camera& cam) {
  bool changed = false;
  float ae[2] = {static_cast<float>(cam.azimuth), static_cast<float>(cam.elevation)};
  // The fields take what the label leaves: the label stays whole in a narrow panel.
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x -
                          ImGui::CalcTextSize("Azimuth, elevation").x -
                          ImGui::GetStyle().ItemInnerSpacing.x);
  if (ImGui::DragFloat2("Azimuth, elevation", ae, 0.5f, -360.0f, 360.0f, "%.1f°")) {
    cam.azimuth = ae[0];
    cam.elevation =
        std::clamp(static_cast<double>(ae[1]), -Camera::kMaxElevation, Camera::kMaxElevation);
    changed = true;
  }
  tooltip("Degrees: azimuth about +y (0 = eye on +z), elevation about the camera's x axis");
  float roll = static_cast<float>(cam.roll);
  if (ImGui::DragFloat("Roll", &roll, 0.5f, -180.0f, 180.0f, "%.1f°")) {
    cam.roll = roll;
    changed = true;
  }
  tooltip("Degrees about the line of sight; positive turns the picture clockwise ([ and ] keys)");
  float zoom = static_cast<float>(cam.zoom);
  if (ImGui::DragFloat("Zoom", &zoom, 0.01f, static_cast<float>(Camera::kMinZoom),
                       static_cast<float>(Camera::kMaxZoom), "%.3f",
                       ImGuiSliderFlags_Logarithmic)) {
    cam.zoom = std::max(static_cast<double>(zoom), Camera::kMinZoom);
    changed = true;
  }
  tooltip("1: the bounding sphere just fits the view height");
  int proj = cam.projection == Projection::Perspective ? 0 : 1;
  changed |= ImGui::RadioButton("Perspective", &proj, 0);
  tooltip("30 degree vertical field of view");
  ImGui::SameLine();
  changed |= ImGui::RadioButton("Orthographic", &proj, 1);
  tooltip("Parallel rays; the view height is the box diagonal / zoom");
  cam.projection = proj == 0 ? Projection::Perspective : Projection::Orthographic;
  // The named views of docs/contract.md §2 (on volumes without orientation: the voxel frame's).
  for (const NamedView& v : kNamedViews) {
    const char label[2] = {static_cast<char>(v.name[0] - 'a' + 'A'), '\0'};
    if (ImGui::Button(label)) {
      lookFrom(cam, v);
      changed = true;
    }
    tooltip(v.name);
    ImGui::SameLine();
  }
  ImGui::NewLine();
  if (ImGui::Button("Reset (R)")) {
    cam = Camera{};
    changed = true;
  }
  tooltip("Azimuth 30, elevation 20, zoom 1, no pan");
  return changed;
}

std::array<std::string, 3> patientPlaneNames(const glm::dmat3& boxToDisplay) {
  // Display axis -> the patient's side at its low and its high end.
  const char* low[] = {"R", "I", "P"};
  const char* high[] = {"L", "S", "A"};
  std::array<std::string, 3> names;
  for (int a = 0; a < 3; ++a) {
    const glm::dvec3 d = boxToDisplay[a];  // where voxel axis a points in the display frame
    int c = 0;
    for (int k = 1; k < 3; ++k) {
      c = std::abs(d[k]) > std::abs(d[c]) ? k : c;
    }
    const bool up = d[c] > 0.0;
    names[static_cast<std::size_t>(a)] =
        std::string(up ? low[c] : high[c]) + "-" + (up ? high[c] : low[c]) + " planes";
  }
  return names;
}

bool drawCrop(RenderSettings& s, const std::array<int, 3>& dims,
              const std::array<std::string, 3>& planeNames) {
  bool on = s.crop.has_value();
  bool changed = ImGui::Checkbox("Crop box", &on);
  tooltip(
      "Keep the part of the volume between six planes (voxels from the low corner); rays "
      "enter and leave at them, the exact last segment included");
  if (changed) {
    if (on) {
      s.crop = std::array<double, 6>{0.0, 1.0 * dims[0], 0.0, 1.0 * dims[1], 0.0, 1.0 * dims[2]};
    } else {
      s.crop.reset();
    }
  }
  // The planes show (greyed, the whole volume) while the box is off, so that ticking or
  // unticking it moves nothing under the pointer.
  const std::array<double, 6> whole{0.0, 1.0 * dims[0], 0.0, 1.0 * dims[1], 0.0, 1.0 * dims[2]};
  std::array<double, 6> c = s.crop.value_or(whole);
  ImGui::BeginDisabled(!s.crop);
  for (std::size_t a = 0; a < 3; ++a) {
    float lo = static_cast<float>(c[2 * a]);
    float hi = static_cast<float>(c[2 * a + 1]);
    const float n = static_cast<float>(dims[a]);
    if (ImGui::DragFloatRange2(planeNames[a].c_str(), &lo, &hi, 0.25f, 0.0f, n, "%.1f", "%.1f",
                               ImGuiSliderFlags_AlwaysClamp) &&
        s.crop) {
      c[2 * a] = std::clamp(lo, 0.0f, n - 0.5f);
      c[2 * a + 1] = std::clamp(hi, static_cast<float>(c[2 * a]) + 0.5f, n);
      s.crop = c;
      changed = true;
    }
  }
  changed |= fieldCheckbox(s, "render.cropInverse");
  if (ImGui::Button("Whole volume") && s.crop) {
    s.crop = whole;
    changed = true;
  }
  ImGui::EndDisabled();
  return changed;
}

}  // namespace tfs::ui
