// Label files (docs/contract.md §4, §9): label tables in 3D Slicer's colour-table text (`id name R
// G B A`, 0–255, `#` comments; A/255 is the opacity factor m, A = 0 hides the label) or ITK-SNAP's
// label description file (`IDX R G B A VIS MSH "LABEL"`, A in [0, 1]), the table as a scene embeds
// it, and label maps read through the volume loaders.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "renderer/volume/labels.h"
#include "renderer/volume/volume.h"

namespace tfs {

/// Parses a label table, the format told from the content (a quoted name at a line's end is
/// ITK-SNAP's; else Slicer's). Throws InputError "FILE: line N: problem".
LabelTable parseLabelTable(const std::string& text, const std::string& file);
/// Reads and parses a label table file.
LabelTable loadLabelTable(const std::string& path);
/// The table in 3D Slicer's colour-table text (what Slicer and TF Studio read back): entries
/// without a colour are written grey, hidden ones with A = 0. Names have their spaces replaced by
/// underscores (Slicer's names are one word).
std::string labelTableToSlicer(const LabelTable& table);

/// The table as a scene embeds it: {"labels": [{"id", "name", "color": [r, g, b] | absent,
/// "opacity", "visible"}, ...]}.
nlohmann::json labelTableToJson(const LabelTable& table);
/// Reads labelTableToJson's object; errors name `where` (FILE: JSON.PATH).
LabelTable labelTableFromJson(const nlohmann::json& j, const std::string& where);

/// Loads the label map at `path` (any integer volume the loaders read) and checks it against
/// `intensity` (labelMapFromVolume).
LabelMap loadLabelMap(const std::string& path, const Volume& intensity);

}  // namespace tfs
