// Writes any volume TF Studio reads as raw stored voxels (x fastest, little-endian) and prints
// what the raw file needs beside it as one JSON line (dims, type, spacing, slope, intercept):
// scripts/measure/gpu-bench carries the head CT this way to the lean benchmark, which reads raw
// files only.
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include "renderer/formats/volume/volume_loader.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: tfs_volume_to_raw VOLUME OUT.raw\n";
    return 2;
  }
  try {
    const tfs::Volume v = tfs::loadVolume(argv[1]);
    std::ofstream out(argv[2], std::ios::binary);
    out.write(reinterpret_cast<const char*>(v.data.data()),
              static_cast<std::streamsize>(v.data.size()));
    if (!out.flush()) {
      std::cerr << "error: " << argv[2] << ": cannot write\n";
      return 1;
    }
    const nlohmann::json info = {{"dims", {v.dims[0], v.dims[1], v.dims[2]}},
                                 {"type", tfs::voxelTypeName(v.type)},
                                 {"spacing", {v.spacing.x, v.spacing.y, v.spacing.z}},
                                 {"slope", v.slope},
                                 {"intercept", v.intercept}};
    std::cout << info.dump() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
