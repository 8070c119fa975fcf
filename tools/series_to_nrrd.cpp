// Writes every step of a series (any that TF Studio reads: synthetic:beating:N:T, a folder of
// volumes, ...) as one raw 4D NRRD with its time axis last: scripts/measure/series-bench makes
// the playback benchmark's series this way. Written under OUT.partial, then renamed.
#include <cstdio>
#include <fstream>
#include <iostream>

#include "renderer/formats/volume/time_series.h"

namespace {

const char* nrrdType(tfs::VoxelType t) {
  switch (t) {
    case tfs::VoxelType::UInt8:
      return "uchar";
    case tfs::VoxelType::Int16:
      return "short";
    case tfs::VoxelType::UInt16:
      return "ushort";
    case tfs::VoxelType::Float32:
      return "float";
  }
  return "uchar";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: tfs_series_to_nrrd SERIES OUT.nrrd\n";
    return 2;
  }
  const std::string out = argv[2];
  const std::string partial = out + ".partial";
  try {
    const auto series = tfs::openTimeSeries(argv[1]);
    const tfs::Volume& g = series->grid();
    std::ofstream f(partial, std::ios::binary);
    f << "NRRD0004\ntype: " << nrrdType(g.type) << "\ndimension: 4\nsizes: " << g.dims[0] << " "
      << g.dims[1] << " " << g.dims[2] << " " << series->steps()
      << "\nkinds: domain domain domain time\nspacings: " << g.spacing.x << " " << g.spacing.y
      << " " << g.spacing.z << " nan\nencoding: raw\nendian: little\n\n";
    for (int t = 0; t < series->steps(); ++t) {
      const tfs::Volume v = series->step(t);
      f.write(reinterpret_cast<const char*>(v.data.data()),
              static_cast<std::streamsize>(v.data.size()));
    }
    if (!f.flush()) {
      std::cerr << "error: " << partial << ": cannot write\n";
      std::remove(partial.c_str());
      return 1;
    }
    f.close();
    if (std::rename(partial.c_str(), out.c_str()) != 0) {
      std::cerr << "error: " << out << ": cannot rename the written file into place\n";
      return 1;
    }
    std::cout << "wrote " << out << ": " << series->steps() << " steps\n";
  } catch (const std::exception& e) {
    std::remove(partial.c_str());
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
