// Converts any importable transfer function (FILE or FILE#NAME) into a TF Studio preset:
// used by scripts/convert-slicer-presets to make built-ins from Slicer's presets.
#include <iostream>

#include <nlohmann/json.hpp>

#include "renderer/core/error.h"
#include "renderer/formats/tf/preset_io.h"
#include "renderer/formats/tf/tf_formats.h"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: tfs_convert_tf SOURCE[#NAME] OUT.json [NAME]\n";
    return 2;
  }
  try {
    tfs::TransferFunction tf = tfs::loadAnyTransferFunction(argv[1]);
    if (argc > 3) {
      tf.name = argv[3];
    }
    tf.extra["source"] = nlohmann::json(std::string("converted from ") + argv[1] +
                                        " (3D Slicer presets, BSD-style licence)")
                             .dump();
    tfs::savePreset(tf, argv[2]);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
