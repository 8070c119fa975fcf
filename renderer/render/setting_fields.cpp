// The field tables of RenderSettings and Camera, and the checks and text forms every field
// shares (the files' and the command line's).
#include "renderer/render/setting_fields.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <initializer_list>
#include <sstream>
#include <stdexcept>

#include "renderer/core/error.h"
#include "renderer/core/setting_ranges.h"
#include "renderer/render/classification.h"

namespace tfs {

namespace {

FieldInfo ranged(const SettingRange& r, const char* label, const char* help, const char* tip = "") {
  FieldInfo i;
  i.tip = tip;
  i.name = r.name;
  i.flag = r.flag;
  i.label = label;
  i.help = help;
  i.range = r.range;
  i.slider = r.slider;
  i.logarithmic = r.logarithmic;
  return i;
}

FieldInfo plain(const char* name, const char* flag, const char* label, const char* help,
                const char* tip = "") {
  FieldInfo i;
  i.tip = tip;
  i.name = name;
  i.flag = flag;
  i.label = label;
  i.help = help;
  return i;
}

// Each maker takes an accessor `a(s) -> member&` (a generic lambda, so that it serves the const
// and the mutable struct alike) and builds the field's get and set from it.

template <typename T, typename A>
Field<T> number(FieldInfo i, A a) {
  i.type = FieldType::Number;
  return {std::move(i), [a](const T& s) -> FieldValue { return a(s); },
          [a](T& s, const FieldValue& v) { a(s) = std::get<double>(v); }};
}

template <typename T, typename A>
Field<T> optionalNumber(FieldInfo i, A a) {
  i.type = FieldType::Number;
  i.optional = true;
  return {std::move(i),
          [a](const T& s) -> FieldValue { return a(s) ? FieldValue{*a(s)} : FieldValue{}; },
          [a](T& s, const FieldValue& v) {
            if (std::holds_alternative<double>(v)) {
              a(s) = std::get<double>(v);
            } else {
              a(s).reset();
            }
          }};
}

template <typename T, typename A>
Field<T> integer(FieldInfo i, A a) {
  i.type = FieldType::Integer;
  return {std::move(i), [a](const T& s) -> FieldValue { return static_cast<long long>(a(s)); },
          [a](T& s, const FieldValue& v) { a(s) = static_cast<int>(std::get<long long>(v)); }};
}

template <typename T, typename A>
Field<T> toggle(FieldInfo i, A a, const char* off = "off", const char* on = "on") {
  i.type = FieldType::Switch;
  i.names = {off, on};
  return {std::move(i), [a](const T& s) -> FieldValue { return static_cast<bool>(a(s)); },
          [a](T& s, const FieldValue& v) { a(s) = std::get<bool>(v); }};
}

template <typename T, typename E, std::size_t N, typename A>
Field<T> choice(FieldInfo i, const std::array<EnumName<E>, N>& table, A a) {
  i.type = FieldType::Choice;
  i.names = namesOf(table);
  return {std::move(i),
          [a, &table](const T& s) -> FieldValue { return std::string(nameOf(table, a(s))); },
          [a, &table](T& s, const FieldValue& v) {
            a(s) = valueOf(table, std::get<std::string>(v)).value_or(a(s));
          }};
}

template <typename T, std::size_t N, typename A>
Field<T> numbers(FieldInfo i, A a) {
  i.type = FieldType::Numbers;
  i.count = N;
  return {std::move(i),
          [a](const T& s) -> FieldValue {
            std::vector<double> out(N);
            for (std::size_t k = 0; k < N; ++k) {
              out[k] = a(s)[static_cast<int>(k)];
            }
            return out;
          },
          [a](T& s, const FieldValue& v) {
            const auto& list = std::get<std::vector<double>>(v);
            for (std::size_t k = 0; k < N; ++k) {
              a(s)[static_cast<int>(k)] = list[k];
            }
          }};
}

template <typename T, typename A>
Field<T> box(FieldInfo i, A a) {
  i.type = FieldType::Box;
  i.optional = true;
  i.count = 6;
  return {std::move(i),
          [a](const T& s) -> FieldValue {
            if (!a(s)) {
              return {};
            }
            return std::vector<double>(a(s)->begin(), a(s)->end());
          },
          [a](T& s, const FieldValue& v) {
            if (!std::holds_alternative<std::vector<double>>(v)) {
              a(s).reset();
              return;
            }
            const auto& list = std::get<std::vector<double>>(v);
            std::array<double, 6> c{};
            std::copy(list.begin(), list.end(), c.begin());
            a(s) = c;
          }};
}

template <typename T, typename A>
Field<T> light(FieldInfo i, A a) {
  i.type = FieldType::Light;
  return {std::move(i), [a](const T& s) -> FieldValue { return lightText(a(s)); },
          [a](T& s, const FieldValue& v) {
            a(s) = parseLight(std::get<std::string>(v)).value_or(a(s));
          }};
}

using R = RenderSettings;

std::vector<Field<R>> makeShadowFields() {
  return {
      toggle<R>(
          plain("render.shadows.enabled", "--shadows", "Shadows",
                "Shadows and single scattering from one directional light on|off "
                "(docs/contract.md §7)",
                "Each sample's light is dimmed by the transmittance toward the light through "
                "the same TF. Off: the emission-absorption model alone."),
          [](auto& s) -> auto& { return s.shadows.enabled; }),
      choice<R>(
          plain("render.shadows.mode", "--shadow-mode", "Shadow mode",
                "exact (a shadow ray marched per sample: the reference) or volume (a light "
                "volume built when the TF, light or crop changes: interactive)",
                "volume: the transmittance toward the light is computed once per texel of a "
                "grid over the volume and looked up, so a frame costs little more than without "
                "shadows; it is a little softer than exact (docs/performance.md gives the "
                "error). exact: every sample marches its own shadow ray, the reference, many "
                "times slower."),
          kShadowModeNames, [](auto& s) -> auto& { return s.shadows.mode; }),
      light<R>(
          plain("render.shadows.light", "--light", "Light",
                "The light: camera:AZ,EL (degrees from the line of sight; camera:0,0 is "
                "the headlight) or world:X,Y,Z (toward the light, display frame)"),
          [](auto& s) -> auto& { return s.shadows.light; }),
      number<R>(
          ranged(ranges::kShadowAmbient, "Shadow ambient",
                 "The part of the light that no shadow takes (shadows never go black)"),
          [](auto& s) -> auto& { return s.shadows.ambient; }),
      number<R>(
          ranged(ranges::kAnisotropy, "Anisotropy",
                 "Henyey-Greenstein G: 0 scatters evenly, > 0 forward (toward the eye from a "
                 "light behind)"),
          [](auto& s) -> auto& { return s.shadows.anisotropy; }),
  };
}

std::vector<Field<R>> makeShadingFields() {
  return {
      toggle<R>(
          plain("render.shading.enabled", "--shading", "Gradient shading",
                "Blinn-Phong gradient shading on|off (on the TF colour, before "
                "association); default: the preset's, else off",
                "Blinn-Phong with the central-difference gradient as normal, light at the "
                "eye"),
          [](auto& s) -> auto& { return s.shading.enabled; }),
      number<R>(
          ranged(ranges::kAmbient, "Ambient", "Ambient term (default: the preset's)"),
          [](auto& s) -> auto& { return s.shading.ambient; }),
      number<R>(
          ranged(ranges::kDiffuse, "Diffuse", "Diffuse (Lambert) term"),
          [](auto& s) -> auto& { return s.shading.diffuse; }),
      number<R>(
          ranged(ranges::kSpecular, "Specular", "Specular (Blinn-Phong) term"),
          [](auto& s) -> auto& { return s.shading.specular; }),
      number<R>(
          ranged(ranges::kShininess, "Shininess", "Specular exponent"),
          [](auto& s) -> auto& { return s.shading.shininess; }),
  };
}

/// How a multi-channel volume's channels meet (docs/model.md, Channels).
Field<R> mixField() {
  return choice<R>(
      plain("render.mix", "--mix", "Channel mix",
            "How several channels meet: physical (media in one space, exact), additive "
            "(images summed) or max (MIPs summed)",
            "Physical: every channel absorbs and emits in the same space, so their "
            "extinctions and emissions add, as the emission-absorption model says. "
            "Additive: each channel composited alone and the images summed (napari's "
            "blending). Max: each channel's MIP, summed (the fluorescence convention)."),
      kChannelMixNames, [](auto& s) -> auto& { return s.mix; });
}

std::vector<Field<R>> makeRenderFields() {
  std::vector<Field<R>> fields = {
      choice<R>(
          plain("render.mode", "--mode", "Mode", "composite (emission-absorption) or mip"),
          kRenderModeNames, [](auto& s) -> auto& { return s.mode; }),
      number<R>(
          ranged(ranges::kStep, "Step (voxels)", "Sample step in voxels"),
          [](auto& s) -> auto& { return s.step; }),
      optionalNumber<R>(
          ranged(ranges::kReferenceStep, "Reference step",
                 "Reference step in voxels (overrides the preset's)"),
          [](auto& s) -> auto& { return s.referenceStep; }),
      choice<R>(
          plain("render.compositing", "--compositing", "Compositing",
                "front-to-back or back-to-front"),
          kCompositingNames, [](auto& s) -> auto& { return s.compositing; }),
      toggle<R>(
          plain("render.earlyTermination", "--early-termination", "Early ray termination",
                "Early ray termination on|off (front-to-back only)"),
          [](auto& s) -> auto& { return s.earlyTermination; }),
      number<R>(
          ranged(ranges::kErtThreshold, "Termination threshold",
                 "Stop when accumulated opacity reaches T"),
          [](auto& s) -> auto& { return s.ertThreshold; }),
      toggle<R>(
          plain("render.opacityCorrection", "--opacity-correction", "Opacity correction",
                "Opacity correction on|off",
                "On: A = 1 - (1 - alpha)^(step / reference step), so the image does not "
                "change with the step. Off: alpha is used as it is and the image darkens or "
                "fades as the step changes."),
          [](auto& s) -> auto& { return s.opacityCorrection; }),
      toggle<R>(
          plain("render.associated", "--associated", "Associated colours",
                "Associated (opacity-weighted) colours on|off",
                "On: each sample emits Ĉ·A (opacity-weighted), as the compositing equations "
                "require. Off: the non-associated colour Ĉ goes in as it is. This is "
                "physically wrong for these equations: transparent samples still add "
                "colour, so the image brightens and fringes."),
          [](auto& s) -> auto& { return s.associated; }),
      toggle<R>(
          plain("render.jitter", "--jitter", "Jitter", "Jitter the sample offset per ray on|off",
                "Offset each ray's samples by a per-pixel random fraction of a step: turns "
                "wood-grain artefacts into fine noise (no effect with pre-integrated "
                "classification, whose samples sit at the segments' ends)"),
          [](auto& s) -> auto& { return s.jitter; }),
      toggle<R>(
          plain("render.exactFiltering", "--filtering", "Exact filtering",
                "exact: trilinear in float in the shader; hardware: the texture unit's "
                "filtering",
                "Trilinear interpolation in float in the shader. Off: the texture unit's "
                "filtering, faster on GPUs but with fixed-point weights (8 bits of "
                "fraction: errors up to ~1/512 of a neighbour step; on llvmpipe the two give the "
                "same image)"),
          [](auto& s) -> auto& { return s.exactFiltering; }, "hardware", "exact"),
      toggle<R>(
          plain("render.emptySpaceSkipping", "--skipping", "Empty-space skipping",
                "Empty-space skipping on|off (the same image; skips blocks whose samples "
                "are all transparent)",
                "Skip the blocks of the volume where every sample classifies to opacity 0: "
                "the same image, fewer samples (front-to-back with associated colours; "
                "the block ranges are recomputed when the TF changes)"),
          [](auto& s) -> auto& { return s.emptySpaceSkipping; }),
      choice<R>(
          plain("render.classification", "--classification", "Classification",
                "post: look the interpolated sample up in the TF; pre-integrated: "
                "integrate the TF over each segment's front and back values (steep TFs at "
                "large steps)",
                "Classify each segment between two samples by its front and back values "
                "through a 2D table integrated through the TF: thin features of a steep TF "
                "stay visible at large steps. Off: post-classification, the interpolated "
                "sample looked up in the TF. The table (1024 x 1024) is rebuilt on each TF "
                "edit."),
          kClassificationNames, [](auto& s) -> auto& { return s.classification; }),
      numbers<R, 3>(
          ranged(ranges::kBackground, "Background", "Background R,G,B"),
          [](auto& s) -> auto& { return s.background; }),
  };
  for (auto& f : makeShadingFields()) {
    fields.push_back(std::move(f));
  }
  for (auto& f : makeShadowFields()) {
    fields.push_back(std::move(f));
  }
  fields.push_back(box<R>(
      ranged(ranges::kCrop, "Crop box",
             "Keep the box between the planes X0,X1,Y0,Y1,Z0,Z1 (voxels from the low "
             "corner; 0..nx is the whole box along x)"),
      [](auto& s) -> auto& { return s.crop; }));
  fields.push_back(toggle<R>(
      plain("render.cropInverse", "--crop-inverse", "Crop away the inside",
            "Inverse crop on|off: keep the volume outside the crop box instead of inside",
            "Cut the crop box out of the volume: rays cross the whole box but not the crop "
            "box, entering and leaving its faces with the exact last segment"),
      [](auto& s) -> auto& { return s.cropInverse; }));
  fields.push_back(integer<R>(
      ranged(ranges::kTableSize, "TF table size",
             "Entries of the baked TF table (more: finer steep TFs)"),
      [](auto& s) -> auto& { return s.tableSize; }));
  return fields;
}

std::vector<Field<Camera>> makeCameraFields() {
  using C = Camera;
  return {
      choice<C>(
          plain("camera.projection", "--projection", "Projection", "perspective or orthographic"),
          kProjectionNames, [](auto& c) -> auto& { return c.projection; }),
      number<C>(
          ranged(ranges::kAzimuth, "Azimuth", "Degrees about +y"),
          [](auto& c) -> auto& { return c.azimuth; }),
      number<C>(
          ranged(ranges::kElevation, "Elevation", "Degrees about the camera x axis"),
          [](auto& c) -> auto& { return c.elevation; }),
      number<C>(
          ranged(ranges::kZoom, "Zoom", "1 = bounding sphere fits the image height"),
          [](auto& c) -> auto& { return c.zoom; }),
      number<C>(
          ranged(ranges::kRoll, "Roll",
                 "Degrees about the line of sight; positive turns the picture clockwise"),
          [](auto& c) -> auto& { return c.roll; }),
      numbers<C, 2>(
          ranged(ranges::kPan, "Pan", "Orbit centre offset in the view plane, in box diagonals"),
          [](auto& c) -> auto& { return c.pan; }),
  };
}

std::string quotedNames(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) {
    out += std::string(out.empty() ? "" : " or ") + "\"" + n + "\"";
  }
  return out;
}

std::string boxProblem(const std::vector<double>& c) {
  for (std::size_t a = 0; a < 3; ++a) {
    if (!(c[2 * a + 1] > c[2 * a])) {
      return "expected [x0, x1, y0, y1, z0, z1] in voxels with 0 <= low < high";
    }
  }
  return "";
}

}  // namespace

std::string FieldInfo::key() const {
  const std::string n = name;
  const auto dot = n.find('.');
  return dot == std::string::npos ? n : n.substr(dot + 1);
}

std::span<const Field<RenderSettings>> renderFields() {
  static const std::vector<Field<RenderSettings>> fields = [] {
    std::vector<Field<RenderSettings>> f = makeRenderFields();
    f.push_back(mixField());
    return f;
  }();
  return fields;
}

std::span<const Field<Camera>> cameraFields() {
  static const std::vector<Field<Camera>> fields = makeCameraFields();
  return fields;
}

const Field<RenderSettings>& renderField(std::string_view name) {
  for (const auto& f : renderFields()) {
    if (name == f.name) {
      return f;
    }
  }
  throw std::logic_error("no render field " + std::string(name));
}

const FieldInfo* findField(std::string_view name) {
  for (const auto& f : renderFields()) {
    if (name == f.name) {
      return &f;
    }
  }
  for (const auto& f : cameraFields()) {
    if (name == f.name) {
      return &f;
    }
  }
  return nullptr;
}

std::optional<std::string> fieldProblem(const FieldInfo& f, const FieldValue& v) {
  if (std::holds_alternative<std::monostate>(v) && f.optional) {
    return std::nullopt;  // unset; a required field goes on to say what it expects
  }
  const std::string inRange = "expected a number in " + rangeText(f.range);
  switch (f.type) {
    case FieldType::Number:
      if (!std::holds_alternative<double>(v) || !f.range.contains(std::get<double>(v))) {
        return inRange;
      }
      return std::nullopt;
    case FieldType::Integer: {
      const auto* i = std::get_if<long long>(&v);
      if (i == nullptr || !f.range.contains(static_cast<double>(*i))) {
        return "expected an integer in " + rangeText(f.range);
      }
      return std::nullopt;
    }
    case FieldType::Switch:
      if (!std::holds_alternative<bool>(v)) {
        return std::string("expected true or false");
      }
      return std::nullopt;
    case FieldType::Choice: {
      const auto* s = std::get_if<std::string>(&v);
      if (s == nullptr || std::find(f.names.begin(), f.names.end(), *s) == f.names.end()) {
        return "expected " + quotedNames(f.names);
      }
      return std::nullopt;
    }
    case FieldType::Numbers:
    case FieldType::Box: {
      const auto* list = std::get_if<std::vector<double>>(&v);
      if (list == nullptr || list->size() != f.count) {
        return "expected " + std::to_string(f.count) + " numbers";
      }
      for (double x : *list) {
        if (!f.range.contains(x)) {
          return inRange;
        }
      }
      if (f.type == FieldType::Box) {
        if (std::string p = boxProblem(*list); !p.empty()) {
          return p;
        }
      }
      return std::nullopt;
    }
    case FieldType::Light: {
      const auto* s = std::get_if<std::string>(&v);
      if (s == nullptr || !parseLight(*s)) {
        return std::string("expected camera:AZ,EL (|EL| <= 90) or world:X,Y,Z (not 0,0,0)");
      }
      return std::nullopt;
    }
  }
  return std::string("unknown field type");
}

FieldValue parseFieldText(const FieldInfo& f, const std::string& text) {
  const std::string where = std::string(f.flag) + ": '" + text + "'";
  FieldValue v;
  switch (f.type) {
    case FieldType::Number:
      return parseNumber(text, f.flag, f.range);
    case FieldType::Integer:
      return parseInteger(text, f.flag, static_cast<long long>(std::ceil(f.range.lo)),
                          static_cast<long long>(std::floor(f.range.hi)));
    case FieldType::Switch:
      if (text == f.names[0] || text == f.names[1]) {
        return text == f.names[1];
      }
      throw InputError(std::string(f.flag) + ": expected " + f.names[0] + " or " + f.names[1] +
                       ", got '" + text + "'");
    case FieldType::Choice:
    case FieldType::Light:
      v = text;
      break;
    case FieldType::Numbers:
    case FieldType::Box: {
      std::vector<double> list = parseNumberList(text, f.flag, f.count, f.range);
      if (f.type == FieldType::Box) {
        if (std::string p = boxProblem(list); !p.empty()) {
          throw InputError(where + ": expected X0,X1,Y0,Y1,Z0,Z1 with 0 <= low < high");
        }
      }
      return list;
    }
  }
  if (auto problem = fieldProblem(f, v)) {
    throw InputError(where + ": " + *problem);
  }
  return v;
}

std::string fieldText(const FieldInfo& f, const FieldValue& v) {
  std::ostringstream out;
  if (const auto* b = std::get_if<bool>(&v)) {
    return f.names.size() == 2 ? f.names[*b ? 1 : 0] : (*b ? "on" : "off");
  }
  if (const auto* i = std::get_if<long long>(&v)) {
    return std::to_string(*i);
  }
  // The shortest text that reads back as the same double.
  auto number = [](double d) {
    char buf[32];
    const auto end = std::to_chars(buf, buf + sizeof buf, d).ptr;
    return std::string(buf, end);
  };
  if (const auto* d = std::get_if<double>(&v)) {
    return number(*d);
  }
  if (const auto* s = std::get_if<std::string>(&v)) {
    return *s;
  }
  if (const auto* list = std::get_if<std::vector<double>>(&v)) {
    for (std::size_t k = 0; k < list->size(); ++k) {
      out << (k ? "," : "") << number((*list)[k]);
    }
    return out.str();
  }
  return "";
}

const char* inactiveReason(const RenderSettings& s, std::string_view name) {
  const auto is = [&](std::initializer_list<std::string_view> names) {
    return std::find(names.begin(), names.end(), name) != names.end();
  };
  const bool mip = s.mode == RenderMode::MaximumIntensity;
  if (mip && is({"render.compositing", "render.earlyTermination", "render.ertThreshold",
                 "render.opacityCorrection", "render.referenceStep", "render.associated",
                 "render.emptySpaceSkipping", "render.classification"})) {
    return "Not used by MIP: it takes the TF's colour and opacity at the largest value on each "
           "ray, with no compositing along it.";
  }
  if (mip && name.starts_with("render.shadows.")) {
    return "Not used by MIP: it shows the TF's colour at the largest value, unlit.";
  }
  if (name.starts_with("render.shadows.") && name != "render.shadows.enabled" &&
      !s.shadows.enabled) {
    return "Shadows are off.";
  }
  if (mip && name.starts_with("render.shading.")) {
    return "Not used by MIP: it shows the TF's colour at the largest value, unshaded.";
  }
  const bool btf = s.compositing == Compositing::BackToFront;
  if (btf && is({"render.earlyTermination", "render.ertThreshold"})) {
    return "Unavailable in back-to-front: the opacity in front of a sample is not known until "
           "the ray has ended, so there is nothing to stop on.";
  }
  if (name == "render.ertThreshold" && !s.earlyTermination) {
    return "Early termination is off.";
  }
  if (name == "render.emptySpaceSkipping" && btf) {
    return "Empty-space skipping leaps ahead along the ray: it works front-to-back only.";
  }
  if (name == "render.emptySpaceSkipping" && !s.associated) {
    return "Empty-space skipping needs associated colours (a sample of opacity 0 then adds "
           "nothing).";
  }
  if (name == "render.cropInverse" && !s.crop) {
    return "There is no crop box.";
  }
  if (name == "render.referenceStep" && !s.opacityCorrection) {
    return "Opacity correction is off: the TF's opacities apply per sample as they are.";
  }
  if (name == "render.jitter" && preIntegrated(s)) {
    return "Pre-integrated classification samples at the segments' ends: nothing to jitter.";
  }
  if (name.starts_with("render.shading.") && name != "render.shading.enabled" &&
      !s.shading.enabled) {
    return "Shading is off.";
  }
  return nullptr;
}

}  // namespace tfs
