// Fuzz targets: every parser of a file a user may open (presets, scenes, animations, each TF
// importer, each volume header), and the pvpython script writer (pv-script: strings only as
// literals). One binary; the target is named by TFS_FUZZ_TARGET (libFuzzer build) or by the first
// argument (replay build). An input is written to a file with the target's name and loaded; an
// InputError is the expected answer to bad input, anything else (another exception, a crash, a
// sanitizer report, an allocation over the fuzzer's limit) is a finding.
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "renderer/core/error.h"
#include "renderer/formats/labels/label_io.h"
#include "renderer/formats/scene/animation.h"
#include "renderer/formats/scene/paraview_export.h"
#include "renderer/formats/scene/python_literal.h"
#include "renderer/formats/scene/scene_io.h"
#include "renderer/formats/tf/preset_io.h"
#include "renderer/formats/tf/tf_formats.h"
#include "renderer/formats/volume/volume_loader.h"
#include "renderer/formats/volume/zarr.h"

namespace {
namespace fs = std::filesystem;

enum class Kind { Preset, Scene, Animation, Tf, Volume, PvScript, LabelTable, Zarr };

struct Target {
  const char* name;
  const char* file;  ///< the input's file name (its extension picks the reader)
  Kind kind;
};

constexpr Target kTargets[] = {
    {"preset", "input.json", Kind::Preset},
    {"scene", "input.scene.json", Kind::Scene},
    {"paraview", "input.json", Kind::Tf},
    {"slicer-xml", "input.xml", Kind::Tf},
    {"slicer-vp", "input.vp", Kind::Tf},
    {"voreen", "input.tfi", Kind::Tf},
    {"inviwo", "input.itf", Kind::Tf},
    {"imagevis3d", "input.1dt", Kind::Tf},
    {"nrrd", "input.nrrd", Kind::Volume},
    {"nifti", "input.nii", Kind::Volume},
    {"nifti-gz", "input.nii.gz", Kind::Volume},
    {"metaimage", "input.mha", Kind::Volume},
    {"npy", "input.npy", Kind::Volume},
    {"npz", "input.npz", Kind::Volume},
    {"invesalius", "main.plist", Kind::Volume},
    {"dicom", "input.dcm", Kind::Volume},
    {"tiff", "input.tif", Kind::Volume},
    {"png-stack", "stack/slice.png", Kind::Volume},
    {"vdb", "input.vdb", Kind::Volume},
    {"pv-script", "input.bin", Kind::PvScript},
    {"imagevis3d-2dt", "input.2dt", Kind::Tf},
    {"animation", "input.json", Kind::Animation},
    {"label-table", "input.ctbl", Kind::LabelTable},
    // OME-Zarr: an array's metadata, an image's metadata (over a fixed level 0), and a chunk of
    // a fixed blosc or zstd array; each opened and its first chunk decoded.
    {"zarr-array", "zarray/.zarray", Kind::Zarr},
    {"zarr-attrs", "attrs/.zattrs", Kind::Zarr},
    {"zarr-chunk-blosc", "blosc/0.0.0", Kind::Zarr},
    {"zarr-chunk-zstd", "zstd/0.0.0", Kind::Zarr},
};

const Target* gTarget = nullptr;
std::string gPath;  ///< where inputs are written
fs::path gDir;      ///< the target's private folder

const Target* findTarget(const char* name) {
  for (const Target& t : kTargets) {
    if (name != nullptr && std::strcmp(t.name, name) == 0) {
      return &t;
    }
  }
  return nullptr;
}

void listTargets() {
  for (const Target& t : kTargets) {
    std::cerr << "  " << t.name << "\n";
  }
}

bool setUp(const char* name) {
  gTarget = findTarget(name);
  if (gTarget == nullptr) {
    std::cerr << "unknown fuzz target '" << (name == nullptr ? "" : name) << "'; targets:\n";
    listTargets();
    return false;
  }
  // A private folder in memory: an input per call, overwritten. The InVesalius target finds a
  // small matrix.dat beside its plist (its data file), the PNG target a folder of one slice.
  const fs::path& dir = gDir =
      fs::temp_directory_path() /
      ("tfs_fuzz_" + std::string(gTarget->name) + "_" + std::to_string(getpid()));
  fs::create_directories(dir / "stack");
  std::ofstream(dir / "matrix.dat", std::ios::binary) << std::string(4096, '\x07');
  // The fixed parts of the zarr targets' stores.
  const std::string array =
      R"({"zarr_format": 2, "shape": [5, 6, 7], "chunks": [4, 4, 4], "dtype": "<u2", )"
      R"("fill_value": 3, "order": "C", "filters": null, "compressor": )";
  fs::create_directories(dir / "zarray");
  fs::create_directories(dir / "attrs" / "0");
  std::ofstream(dir / "attrs" / ".zgroup") << R"({"zarr_format": 2})";
  std::ofstream(dir / "attrs" / "0" / ".zarray") << array << "null}";
  fs::create_directories(dir / "blosc");
  std::ofstream(dir / "blosc" / ".zarray") << array << R"({"id": "blosc", "cname": "lz4"}})";
  fs::create_directories(dir / "zstd");
  std::ofstream(dir / "zstd" / ".zarray") << array << R"({"id": "zstd", "level": 3}})";
  gPath = (dir / gTarget->file).string();
  return true;
}

/// The script with every string literal replaced by '' (comments skipped: they hold
/// apostrophes of their own); the literals in `literals`. False when a literal never closes.
bool blankLiterals(const std::string& script, std::string& blank,
                   std::vector<std::string>& literals) {
  blank.clear();
  for (std::size_t i = 0; i < script.size(); ++i) {
    const char c = script[i];
    if (c == '#') {
      const std::size_t end = script.find('\n', i);
      const std::size_t stop = end == std::string::npos ? script.size() : end;
      blank.append(script, i, stop - i);
      i = stop - 1;
      continue;
    }
    if (c != '\'') {
      blank += c;
      continue;
    }
    std::size_t j = i + 1;
    while (j < script.size() && script[j] != '\'' && script[j] != '\n') {
      j += script[j] == '\\' ? 2 : 1;
    }
    if (j >= script.size() || script[j] != '\'') {
      return false;
    }
    literals.push_back(script.substr(i, j - i + 1));
    blank += "''";
    i = j;
  }
  return true;
}

/// The script writer's property: whatever the strings of the input (the volume's source, the
/// script's data path, the TF's name), the script is printable ASCII, holds exactly the code it
/// holds for empty strings (every string is one literal), and its literals decode back to the
/// strings. Numbers that are not finite are refused (InputError), never written.
void checkPvScript(const std::uint8_t* data, std::size_t size) {
  std::string in(reinterpret_cast<const char*>(data), size);
  auto part = [&in]() {
    const std::size_t cut = in.find('\0');
    std::string p = in.substr(0, cut);
    in = cut == std::string::npos ? "" : in.substr(cut + 1);
    return p;
  };
  const std::string source = part();
  const std::string path = part();
  const std::string name = part();
  double numbers[6] = {0.3, 0.7, 0.3, 32.0, 30.0, 1.0};
  std::memcpy(numbers, in.data(), std::min(in.size(), sizeof numbers));
  tfs::Volume volume = tfs::loadVolume("synthetic:constant:2,2,2:1");
  tfs::ParaViewView view;
  view.volume = &volume;
  view.tf = tfs::TransferFunction::defaultRamp(0.0, 2.0);
  view.settings.shading = {true, numbers[0], numbers[1], numbers[2], numbers[3]};
  view.camera.azimuth = numbers[4];
  view.camera.zoom = numbers[5];
  tfs::ParaViewSource src;
  auto script = [&](const std::string& s, const std::string& p, const std::string& n) {
    volume.source = s;
    src.path = p;
    view.tf.name = n;
    return tfs::paraViewScript(view, src);
  };
  const std::string text = script(source, path, name);
  const std::string plain = script("", "", "");
  for (const char c : text) {
    if ((c < 0x20 && c != '\n') || c >= 0x7f) {
      std::cerr << "finding: pv-script: a byte that is not printable ASCII\n";
      std::abort();
    }
  }
  std::string blank;
  std::string blankPlain;
  std::vector<std::string> literals;
  std::vector<std::string> plainLiterals;
  if (!blankLiterals(text, blank, literals) || !blankLiterals(plain, blankPlain, plainLiterals) ||
      blank != blankPlain) {
    std::cerr << "finding: pv-script: the strings changed the code around them\n";
    std::abort();
  }
  std::vector<std::string> decoded;
  for (const std::string& lit : literals) {
    std::string bytes;
    if (!tfs::pyStrDecode(lit, bytes)) {
      std::cerr << "finding: pv-script: a literal that does not decode: " << lit << "\n";
      std::abort();
    }
    decoded.push_back(bytes);
  }
  for (const std::string* want : {&source, &path}) {
    if (std::find(decoded.begin(), decoded.end(), *want) == decoded.end()) {
      std::cerr << "finding: pv-script: a string did not come back from its literal\n";
      std::abort();
    }
  }
}

/// Loads one input; "" when it was accepted, else the InputError's message.
std::string runOne(const std::uint8_t* data, std::size_t size) {
  if (gTarget->kind != Kind::PvScript) {
    std::ofstream out(gPath, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    switch (gTarget->kind) {
      case Kind::PvScript:
        checkPvScript(data, size);
        break;
      case Kind::Preset:
        tfs::loadPreset(gPath);
        break;
      case Kind::Scene:
        tfs::loadScene(gPath);
        break;
      case Kind::Animation:
        tfs::loadAnimation(gPath);
        break;
      case Kind::LabelTable:
        tfs::loadLabelTable(gPath);
        break;
      case Kind::Tf:
        tfs::importTransferFunctions(gPath, {64, 64, 64}, 100.0);
        break;
      case Kind::Zarr: {
        const tfs::zarr::Store store = tfs::zarr::openStore(fs::path(gPath).parent_path());
        const tfs::zarr::Array& a = store.levels.at(0).array;
        if (a.chunkVoxels() <= (std::size_t{16} << 20)) {  // a legal 1 GiB chunk is slow, not wrong
          tfs::zarr::readChunk(a, std::vector<long long>(a.shape.size(), 0));
        }
        break;
      }
      case Kind::Volume: {
        const bool stack = std::strchr(gTarget->file, '/') != nullptr;
        tfs::loadVolume(stack ? fs::path(gPath).parent_path().string() : gPath);
        break;
      }
    }
  } catch (const tfs::InputError& e) {
    return e.what();  // the expected answer to bad input
  } catch (const std::exception& e) {
    std::cerr << "finding: " << gTarget->name
              << ": an exception other than InputError escaped: " << e.what() << "\n";
    std::abort();
  }
  return {};
}

}  // namespace

#ifdef TFS_LIBFUZZER
extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  if (!setUp(std::getenv("TFS_FUZZ_TARGET"))) {
    std::cerr << "set TFS_FUZZ_TARGET to one of the targets above\n";
    std::exit(2);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  runOne(data, size);
  return 0;
}
#else
/// Replay: tfs_fuzz_replay TARGET [--expect-valid] FILE|FOLDER...: runs every input once (the
/// regression test). With --expect-valid every input must load (the seeds).
int main(int argc, char** argv) {
  if (argc < 3 || !setUp(argv[1])) {
    std::cerr << "usage: tfs_fuzz_replay TARGET [--expect-valid] FILE|FOLDER...\n";
    return 2;
  }
  const bool expectValid = std::strcmp(argv[2], "--expect-valid") == 0;
  int count = 0;
  int refused = 0;
  for (int i = expectValid ? 3 : 2; i < argc; ++i) {
    std::vector<fs::path> inputs;
    if (fs::is_directory(argv[i])) {
      for (const auto& e : fs::directory_iterator(argv[i])) {
        inputs.push_back(e.path());
      }
    } else {
      inputs.emplace_back(argv[i]);
    }
    for (const fs::path& p : inputs) {
      std::ifstream in(p, std::ios::binary);
      const std::string bytes((std::istreambuf_iterator<char>(in)),
                              std::istreambuf_iterator<char>());
      const std::string error =
          runOne(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
      ++count;
      if (!error.empty()) {
        ++refused;
        std::cout << p.filename().string() << ": refused: " << error << "\n";
      }
    }
  }
  std::cout << gTarget->name << ": " << count << " inputs replayed, " << refused
            << " refused, no crash\n";
  std::error_code ec;
  fs::remove_all(gDir, ec);
  return expectValid && refused > 0 ? 1 : 0;
}
#endif
