// Label maps (docs/contract.md §9): an integer volume on the intensity volume's grid, one id per
// voxel (0 = background), and the table that gives each id a name, a colour, an opacity factor m
// and a visible flag. A sample's label is its nearest voxel's (ids are never interpolated). In mode
// `mask` the ray caster scales the TF's opacity by m and takes the label's colour; in mode `off`
// the TF alone classifies. GL-free: the caster, the CPU reference, the probe and the slices share
// these rules.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "renderer/volume/volume.h"

namespace tfs {

enum class LabelMode { Mask, Off };
inline constexpr const char* kLabelModeNames[] = {"mask", "off"};
std::optional<LabelMode> parseLabelMode(const std::string& name);

/// The largest id a label map may hold (the GPU stores ids as 16-bit integers).
inline constexpr int kMaxLabelId = 65535;

struct LabelEntry {
  std::string name;
  /// The label's colour; none: the TF's colour shows through (docs/contract.md §9).
  std::optional<glm::dvec3> colour;
  double opacity = 1.0;  ///< the factor m in [0, 1] on the TF's opacity
  bool visible = true;
  bool operator==(const LabelEntry&) const = default;
};

/// Each id's entry. An id of the map that the table lacks shows with a distinct colour (see
/// completeLabelTable); label 0 without an entry is hidden.
struct LabelTable {
  std::map<int, LabelEntry> entries;
  /// Where the table came from (a file, or empty for the distinct colours), for messages.
  std::string source;
  bool operator==(const LabelTable& o) const { return entries == o.entries; }
};

/// One id per voxel, x fastest, on the grid of the intensity volume it was checked against.
struct LabelMap {
  std::array<int, 3> dims{0, 0, 0};
  std::vector<std::uint16_t> ids;
  std::vector<int> present;  ///< the distinct ids that occur, ascending (0 included when it does)
  std::uint64_t stamp = 0;   ///< a new value for every map made (what caches key on)
  std::string source;
  std::vector<std::string> warnings;  ///< what was assumed of the grid, one line each
  int maxId() const { return present.empty() ? 0 : present.back(); }
  int at(int x, int y, int z) const {
    return ids[(static_cast<std::size_t>(z) * static_cast<std::size_t>(dims[1]) +
                static_cast<std::size_t>(y)) *
                   static_cast<std::size_t>(dims[0]) +
               static_cast<std::size_t>(x)];
  }
};

/// The label map that `labels` holds, checked against `intensity`: every voxel an integer in
/// 0..kMaxLabelId and the same dims; where both are oriented, every corner of the box at the same
/// patient position within 1e-3 mm; where neither is, the same spacing within 1e-3 mm. A map
/// without orientation on an oriented volume takes the volume's grid (a warning says so).
/// Throws InputError "LABELS: problem" naming both files where the grids differ.
LabelMap labelMapFromVolume(const Volume& labels, const Volume& intensity);

/// The distinct colour of id (> 0) when no table gives one: hues by the golden angle, so that
/// neighbouring ids differ (as ITK-SNAP's and Slicer's generic tables do).
glm::dvec3 distinctLabelColour(int id);
/// `table` with an entry for every id of `map` it lacks: label 0 hidden, the others visible in
/// their distinct colour with m = 1, named "Label N".
LabelTable completeLabelTable(const LabelTable& table, const LabelMap& map);

/// What the table says of `id`: (colour or -1 in RGB when it has none, m where visible else 0).
/// Ids without an entry are hidden.
glm::vec4 labelLookup(const LabelTable& table, int id);

/// The GPU's table: `labelTableWidth` entries per row, as many rows as ids up to maxId need,
/// each labelLookup of its id (RGBA floats).
inline constexpr int kLabelTableWidth = 256;
std::vector<float> labelTableTexels(const LabelTable& table, int maxId, int& rows);

/// The nearest voxel's id at texture coordinate tc ([0, 1]^3 over the box; clamped to the edge).
int labelAt(const LabelMap& map, const glm::dvec3& tc);

/// A sample's classification `e` (RGB Ĉ·Ã when associated, else Ĉ; A = Ã, the opacity of one
/// step, corrected from the reference step by `ratio` = Δt̃/Δt_ref, 1 without correction) under
/// label entry `l` (labelLookup's value): α = α_TF·m before the correction, the label's colour
/// where it has one. m = 1 and no colour give e itself.
glm::dvec4 applyLabel(const glm::dvec4& e, const glm::vec4& l, double ratio, bool associated);

}  // namespace tfs
