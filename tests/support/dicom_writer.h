// Writes small DICOM slices through GDCM for the tests (orientation phantoms, hostile series).
#pragma once

#include <filesystem>
#include <glm/vec3.hpp>
#include <string>

namespace tfs::test {

struct DicomSliceSpec {
  glm::dvec3 position{0.0};       ///< Image Position (Patient)
  glm::dvec3 row{1.0, 0.0, 0.0};  ///< Image Orientation (Patient), row direction
  glm::dvec3 col{0.0, 1.0, 0.0};  ///< ... and column direction
  /// Series Instance UID (GDCM makes a new one per file when none is given)
  std::string series = "1.2.826.0.1.3680043.2.1143.7";
  int size = 8;  ///< rows = columns
  /// Temporal Position Identifier (0020,0100) of a series over time; empty: none written.
  std::string temporal;
};

/// Writes one size x size uint16 MR slice; `bytes` (size * size of them) are the pixel values.
/// Returns false when GDCM cannot write it.
bool writeDicomSlice(const std::filesystem::path& file, const DicomSliceSpec& spec,
                     const std::string& bytes);

}  // namespace tfs::test
