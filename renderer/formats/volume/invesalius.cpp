// InVesalius projects: main.plist (pugixml) + the raw matrix it names.
#include "renderer/formats/volume/readers.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <pugixml.hpp>
#include <string>
#include <vector>

#include "renderer/core/error.h"
#include "renderer/core/files.h"
#include "renderer/core/text_util.h"
#include "renderer/formats/volume/io_util.h"

namespace tfs {
namespace fs = std::filesystem;
using namespace detail;  // NOLINT(google-build-using-namespace): the loaders' own helpers

// ---------------------------------------------------------------------------------------------
// InVesalius project (main.plist + matrix.dat)
// ---------------------------------------------------------------------------------------------
Volume loadInVesalius(const std::string& pathIn, LoadControl* control) {
  fs::path plist(pathIn);
  if (fs::is_directory(plist)) {
    plist /= "main.plist";
  }
  pugi::xml_document doc;
  const std::string text = readTextFile(plist.string(), "plist");
  const pugi::xml_parse_result parsed = doc.load_buffer(text.data(), text.size());
  if (!parsed) {
    throw InputError(plist.string() + ": not a readable plist (" + parsed.description() +
                     " at byte " + std::to_string(parsed.offset) + ")");
  }
  const pugi::xml_node root = doc.child("plist").child("dict");
  auto valueOf = [](pugi::xml_node dict, const char* key) {
    for (pugi::xml_node k = dict.child("key"); k; k = k.next_sibling("key")) {
      if (std::string(k.text().get()) == key) {
        return k.next_sibling();
      }
    }
    return pugi::xml_node();
  };
  const pugi::xml_node matrix = valueOf(root, "matrix");
  if (!matrix) {
    throw InputError(plist.string() + ": missing key 'matrix' (is this an InVesalius main.plist?)");
  }
  const std::string dtype = valueOf(matrix, "dtype").text().get();
  const std::string file = valueOf(matrix, "filename").text().get();
  const pugi::xml_node shape = valueOf(matrix, "shape");
  std::vector<long long> s;
  for (pugi::xml_node i = shape.first_child(); i; i = i.next_sibling()) {
    s.push_back(i.text().as_llong(-1));
  }
  if (s.size() != 3) {
    throw InputError(plist.string() + ": matrix.shape: expected 3 integers");
  }
  std::vector<double> sp;
  for (pugi::xml_node i = valueOf(root, "spacing").first_child(); i; i = i.next_sibling()) {
    sp.push_back(i.text().as_double(0.0));
  }
  if (sp.size() != 3 || !(sp[0] > 0 && sp[1] > 0 && sp[2] > 0)) {
    throw InputError(plist.string() + ": spacing: expected 3 positive numbers");
  }
  VoxelType type{};
  if (!parseVoxelType(dtype == "float32" ? "float32" : dtype, type)) {
    throw InputError(plist.string() + ": matrix.dtype: '" + dtype + "' is not supported");
  }
  if (file.empty()) {
    throw InputError(plist.string() + ": matrix.filename: missing");
  }
  RawSpec raw;
  // numpy memmap of shape (z, y, x), x fastest, little-endian.
  if (s[0] <= 0 || s[1] <= 0 || s[2] <= 0 || s[0] > INT32_MAX || s[1] > INT32_MAX ||
      s[2] > INT32_MAX) {
    throw InputError(plist.string() + ": matrix.shape: expected positive sizes");
  }
  raw.dims = {static_cast<int>(s[2]), static_cast<int>(s[1]), static_cast<int>(s[0])};
  raw.type = type;
  raw.spacing = {sp[0], sp[1], sp[2]};
  Volume v = loadRaw(detachedDataPath(plist.string(), "matrix.filename", file), raw, control);
  v.source = pathIn;
  v.modality = trim(valueOf(root, "modality").text().get());
  // The plist keeps no position or direction cosines, only InVesalius's acquisition plane
  // (1 axial, 2 coronal, 3 sagittal). For an axial project the slices run foot to head and
  // InVesalius stores each image flipped top to bottom (the head CT sample shows it: voxel j
  // points to the face, k to the crown), so the axes are L, A, S: LPS with the row axis negated,
  // the column axis left as DICOM's usual row direction gives it. Other planes keep voxel axes.
  if (trim(valueOf(root, "orientation").text().get()) == "1") {
    v.oriented = true;
    v.directions = glm::dmat3(glm::dvec3(1, 0, 0), glm::dvec3(0, -1, 0), glm::dvec3(0, 0, 1));
    v.origin = glm::dvec3(0.0);
    v.orientation = "LPS assumed from InVesalius axial (orientation 1; no cosines recorded)";
  }
  return v;
}

}  // namespace tfs
