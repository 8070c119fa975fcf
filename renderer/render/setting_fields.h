// One field table per concept: each render, shading and camera setting once, with its name in
// scene and settings files, the member it reads and writes, its range and default, its CLI flag
// and its help text. The scene reader and writer, the GUI's remembered settings, the CLI and the
// settings panel's tooltips all walk these tables, so a setting added here reaches all of them
// (and the round-trip tests, which set every field away from its default).
#pragma once

#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "renderer/core/checked_number.h"
#include "renderer/render/render_settings.h"

namespace tfs {

enum class FieldType {
  Number,   ///< a double in `range`
  Integer,  ///< an int in `range`
  Switch,   ///< a bool: true/false in files, `names` (off first) on the command line
  Choice,   ///< an enum by one of `names`
  Numbers,  ///< `count` doubles, each in `range` (a colour, a pan)
  Box,      ///< six doubles in `range`, low < high along each axis (a crop box)
  Light,    ///< a light's direction as text: "camera:AZ,EL" or "world:X,Y,Z" (light.h)
};

/// A field's value as files and the command line carry it: unset (an optional field left out),
/// a switch, an integer, a number, a choice's name, or a list of numbers.
using FieldValue =
    std::variant<std::monostate, bool, long long, double, std::string, std::vector<double>>;

/// What a field is, independent of the struct that holds it.
struct FieldInfo {
  const char* name;      ///< the path in scene files: "render.step", "render.shading.ambient"
  const char* flag;      ///< the CLI flag, or "" where there is none
  const char* label;     ///< the GUI's label
  const char* help;      ///< one line, for --help (and the GUI's tooltip when `tip` is empty)
  const char* tip = "";  ///< the GUI's tooltip, where it says more than the one line
  FieldType type = FieldType::Number;
  bool optional = false;  ///< may be unset (absent or null in files): then the TF's or none
  NumberRange range{-1e300, 1e300};
  NumberRange slider{0.0, 0.0};    ///< the GUI slider's span (SettingRange::slider)
  bool logarithmic = false;        ///< the slider moves in ratios
  std::size_t count = 1;           ///< Numbers: how many
  std::vector<std::string> names;  ///< Choice: every value's name; Switch: {off, on} on the CLI
  /// The key inside the top-level object ("step", "shading.ambient"): the name less its first
  /// part.
  std::string key() const;
};

/// A field of `T` (RenderSettings or Camera): its description and how to read and write it.
template <typename T>
struct Field : FieldInfo {
  std::function<FieldValue(const T&)> get;
  /// Sets a value that fieldProblem() accepted (anything else is a programming error).
  std::function<void(T&, const FieldValue&)> set;
};

/// Every render and shading setting (the "render" object of a scene, docs/contract.md §4, §5).
std::span<const Field<RenderSettings>> renderFields();
/// Every camera setting (the "camera" object).
std::span<const Field<Camera>> cameraFields();
/// The field called `name` ("render.step"), or null.
const FieldInfo* findField(std::string_view name);
/// The render field called `name`; a name not in the table is a programming error (throws).
const Field<RenderSettings>& renderField(std::string_view name);

/// Why the render setting `name` does nothing with the rest of `s` ("MIP does not composite"), or
/// null when it is in effect. The settings panel disables such a field and says why; a test
/// holds it to the caster: flipping a field marked so changes neither the shader variant nor the
/// table's bake, and flipping one not marked changes one of them.
const char* inactiveReason(const RenderSettings& s, std::string_view name);

/// Why `v` is not a valid value of `f` ("expected a number in (0, 10000]"), or nullopt.
std::optional<std::string> fieldProblem(const FieldInfo& f, const FieldValue& v);
/// The value of `f` written as `text` on the command line ("0.5", "on", "0,0,0", "mip").
/// Throws InputError "FLAG: 'TEXT': expected ..." on anything else.
FieldValue parseFieldText(const FieldInfo& f, const std::string& text);
/// `v` as the command line writes it (the inverse of parseFieldText; "" for unset).
std::string fieldText(const FieldInfo& f, const FieldValue& v);

}  // namespace tfs
