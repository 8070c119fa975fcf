// Preset files in the "tfstudio.transfer-function" JSON format (docs/contract.md §3), version 1,
// and version 2 with gradient opacity and 2D widgets (§6).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "renderer/tf/transfer_function.h"

namespace tfs {

inline constexpr const char* kPresetFormat = "tfstudio.transfer-function";
/// The version a preset without gradient opacity or widgets is written as (every reader of
/// version 1 takes it), and the newest this build reads and writes.
inline constexpr int kPresetVersion = 1;
inline constexpr int kPresetVersionGradient = 2;

/// Parses a preset document. Throws InputError "FILE: PATH: problem" (e.g.
/// "bone.json: opacity[3].alpha: expected a number in [0, 1], got 1.5") on any malformed field.
TransferFunction presetFromJson(const nlohmann::json& doc, const std::string& file);
/// The same for a preset object inside a larger document at `jsonPath` (e.g.
/// "transferFunction"): errors read "FILE: transferFunction.opacity[3].alpha: ...".
TransferFunction presetFromJson(const nlohmann::json& doc, const std::string& file,
                                const std::string& jsonPath);
/// Whether `key` means something in a preset of `version`: another program's keys are kept in
/// TransferFunction::extra for saving, and only there (never classified, blended or exported).
bool presetVersionDefines(long long version, const std::string& key);
/// The preset document for `tf`, unknown keys from its source included unless the version it is
/// written as defines them.
nlohmann::json presetToJson(const TransferFunction& tf);

/// Throws InputError "FILE: JSON nested deeper than 256 levels" before a parser would recurse
/// that deep (100,000 nested brackets would overflow the stack).
void checkJsonDepth(const std::string& text, const std::string& file);
/// Reads and parses a JSON file. Throws InputError "FILE: cannot open WHAT: reason" or "FILE:
/// invalid JSON at line L, column C: ...".
nlohmann::json loadJsonFile(const std::string& path, const std::string& what);
/// Loads a preset file. Throws InputError naming the file and the problem (unreadable, bad JSON
/// with its line and column, or a bad field).
TransferFunction loadPreset(const std::string& path);
/// Saves atomically: writes a temporary file in the same folder, then renames it over `path`.
/// Throws Error if the folder is not writable; `path` is then untouched.
void savePreset(const TransferFunction& tf, const std::string& path);

/// Writes `content` to `path` atomically (temporary file + fsync + rename). Throws Error.
void writeFileAtomically(const std::string& path, const std::string& content);
/// The same for `size` bytes at `data` (a volume's voxels).
void writeBytesAtomically(const std::string& path, const void* data, std::size_t size);

}  // namespace tfs
