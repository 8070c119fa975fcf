// Helpers the TF importers share (private to renderer/formats/tf): file text, number lists, and
// the clean-up every imported TF gets (sorted, strictly increasing x, values clamped, validated).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "renderer/tf/transfer_function.h"

namespace tfs::detail {

/// The whole file as text. Throws InputError when it cannot be opened.
std::string readText(const std::string& path);
/// Sorts both curves, nudges repeated x a hair to the right (other tools allow steps), clamps
/// colours and alphas to [0, 1], fills an empty curve, and validates (errors name `where`).
void finishImportedTf(TransferFunction& tf, const std::string& where);
/// The white-space separated numbers of `text`; throws InputError naming `where`.
std::vector<double> parseNumbers(const std::string& text, const std::string& where);
/// One map of a ParaView/VTK colour-map JSON file; approximations go to `warnings`.
TransferFunction fromParaView(const nlohmann::json& m, const std::string& where,
                              std::vector<std::string>& warnings);

/// ImageVis3D .2dt: the 1D part as in .1dt, each swatch as the closest widget (what was
/// approximated goes to `warnings`). Its gradient axis is relative to the volume's largest
/// gradient `gradientMax` (per mm): without it (0) a file with swatches is an InputError.
TransferFunction from2dt(const std::string& text, const std::string& path, double gradientMax,
                         std::vector<std::string>& warnings);

}  // namespace tfs::detail
