// loadVolume: picks the reader for a volume spec (synthetic, raw, folder, glob, or a file by its
// magic bytes, then its extension), and the table of formats that help texts and dialogs read.
#include "renderer/formats/volume/volume_loader.h"

#include <array>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "renderer/core/error.h"
#include "renderer/core/text_util.h"
#include "renderer/formats/volume/readers.h"
#include "renderer/volume/synthetic.h"

namespace tfs {
namespace fs = std::filesystem;
using detail::lower;
using detail::lowerExtension;

namespace {

const std::array<VolumeFormat, 10> kFormats{{
    {"NRRD", {".nrrd", ".nhdr"}, "attached or detached header; raw or gzip"},
    {"NIfTI-1/2", {".nii", ".nii.gz", ".hdr"}, ".hdr with its .img"},
    {"MetaImage", {".mha", ".mhd"}, "raw or compressed"},
    {"DICOM", {".dcm"}, "a file, or a folder of slices"},
    {"image stack", {".tif", ".tiff", ".png"}, "a folder, a glob or a multi-page TIFF"},
    {"OpenVDB", {".vdb"}, "the first grid"},
    {"NumPy", {".npy", ".npz"}, "3D arrays, C or Fortran order"},
    {"InVesalius", {".plist"}, "main.plist or its folder (an extracted .inv3)"},
    {"raw", {".raw"}, "with --raw-dims X,Y,Z and --raw-type"},
    {"synthetic",
     {},
     "synthetic:marschner-lobb[:N], synthetic:sphere[:N], "
     "synthetic:constant:NX,NY,NZ:V"},
}};

/// Extensions of 2D images that make a folder an image stack.
bool isSliceImage(const std::string& ext) {
  return ext == ".png" || ext == ".tif" || ext == ".tiff" || ext == ".jpg" || ext == ".jpeg" ||
         ext == ".exr" || ext == ".bmp" || ext == ".pgm";
}

Volume loadFolder(const std::string& spec, LoadControl* control) {
  std::error_code ec;
  if (fs::exists(fs::path(spec) / "main.plist", ec)) {
    return loadInVesalius(spec, control);
  }
  // A folder of slices: DICOM when its files say so, else 2D images (PNG, TIFF, ...).
  for (const auto& e : fs::directory_iterator(spec, ec)) {
    if (e.is_regular_file(ec) && isSliceImage(lower(e.path().extension().string()))) {
      return loadImageStack(spec, control);
    }
  }
  return loadDicom(spec, control);
}

/// The first bytes of the file, for magic numbers.
std::string fileHead(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string head(352, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  return head;
}

using Reader = Volume (*)(const std::string&, LoadControl*);

/// The reader by content: magic bytes that identify a format whatever the file is called.
Reader readerByMagic(const std::string& head, const std::string& ext) {
  auto at = [&](std::size_t offset, std::string_view magic) {
    return head.size() >= offset + magic.size() &&
           std::string_view(head).substr(offset, magic.size()) == magic;
  };
  if (at(0, "NRRD000")) {
    return loadNrrd;
  }
  if (at(0, "\x93NUMPY")) {
    return loadNpy;
  }
  if (at(128, "DICM")) {
    return loadDicom;
  }
  if (at(344, std::string_view("n+1\0", 4)) || at(344, std::string_view("ni1\0", 4)) ||
      at(4, std::string_view("n+2\0", 4))) {
    return loadNifti;
  }
  if (at(0, "PK\x03\x04") && ext == ".npz") {
    return loadNpz;
  }
  if (at(0, "ObjectType")) {
    return loadMetaImage;
  }
  return nullptr;
}

/// The reader by extension, for files without a magic number we know.
Reader readerByExtension(const std::string& spec, const std::string& ext) {
  if (ext == ".nii" || ext == ".nii.gz" || ext == ".hdr") {
    return loadNifti;
  }
  if (ext == ".mha" || ext == ".mhd") {
    return loadMetaImage;
  }
  if (ext == ".nrrd" || ext == ".nhdr") {
    return loadNrrd;
  }
  if (ext == ".tif" || ext == ".tiff") {
    return loadImageStack;  // a multi-page TIFF
  }
  if (ext == ".vdb") {
    return loadOpenVdb;
  }
  if (ext == ".plist") {
    return loadInVesalius;
  }
  if (ext == ".dcm") {
    return loadDicom;
  }
  if (ext == ".inv3") {
    throw InputError(spec +
                     ": an InVesalius .inv3 is a tar.gz archive; extract it and open the folder "
                     "(or its main.plist)");
  }
  if (ext == ".raw") {
    throw InputError(spec + ": a raw file needs --raw-dims X,Y,Z and --raw-type");
  }
  return nullptr;
}

}  // namespace

std::span<const VolumeFormat> volumeFormats() { return kFormats; }

std::vector<std::string> volumeFileExtensions() {
  std::vector<std::string> out;
  for (const auto& f : kFormats) {
    out.insert(out.end(), f.extensions.begin(), f.extensions.end());
  }
  return out;
}

std::string volumeFormatSummary() {
  std::string out;
  for (const auto& f : kFormats) {
    if (!out.empty()) {
      out += "; ";
    }
    out += f.label;
    for (std::size_t i = 0; i < f.extensions.size(); ++i) {
      out += (i == 0 ? " " : ", ") + f.extensions[i];
    }
    out += std::string(" (") + f.note + ")";
  }
  return out;
}

Volume loadVolume(const std::string& spec, const std::optional<RawSpec>& raw,
                  LoadControl* control) {
  if (spec.rfind("synthetic:", 0) == 0) {
    return makeSynthetic(spec);
  }
  if (raw) {
    return loadRaw(spec, *raw, control);
  }
  const bool glob = spec.find_first_of("*?[") != std::string::npos;
  std::error_code ec;
  if (!fs::exists(spec, ec)) {
    if (glob) {
      return loadImageStack(spec, control);
    }
    throw InputError(spec + ": no such file");
  }
  if (fs::is_directory(spec, ec)) {
    return loadFolder(spec, control);
  }
  // Content first (magic bytes), then the extension.
  const std::string ext = lowerExtension(spec);
  Reader reader = readerByMagic(fileHead(spec), ext);
  if (reader == nullptr) {
    reader = readerByExtension(spec, ext);
  }
  if (reader == nullptr) {
    throw InputError(spec + ": unknown volume format (supported: " + volumeFormatSummary() + ")");
  }
  return reader(spec, control);
}

}  // namespace tfs
