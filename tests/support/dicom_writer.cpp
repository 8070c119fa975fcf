#include "tests/support/dicom_writer.h"

#include <gdcmImageWriter.h>
#include <gdcmUIDGenerator.h>
#include <gdcmUIDs.h>

#include <cstdint>
#include <cstring>

namespace tfs::test {

namespace {
void insertText(gdcm::DataSet& ds, const gdcm::Tag& tag, const std::string& text) {
  gdcm::DataElement e(tag);
  e.SetByteValue(text.data(), static_cast<std::uint32_t>(text.size()));
  ds.Insert(e);
}
}  // namespace

bool writeDicomSlice(const std::filesystem::path& file, const DicomSliceSpec& spec,
                     const std::string& bytes) {
  gdcm::ImageWriter writer;
  gdcm::Image& img = writer.GetImage();
  // Three dimensions (one frame): GDCM keeps only as many origin coordinates as dimensions.
  img.SetNumberOfDimensions(3);
  const auto n = static_cast<unsigned int>(spec.size);
  const unsigned int dims[3] = {n, n, 1};
  img.SetDimensions(dims);
  img.SetSpacing(0, 1.0);
  img.SetSpacing(1, 1.0);
  img.SetSpacing(2, 1.0);
  const double origin[3] = {spec.position.x, spec.position.y, spec.position.z};
  img.SetOrigin(origin);
  const double cosines[6] = {spec.row.x, spec.row.y, spec.row.z,
                             spec.col.x, spec.col.y, spec.col.z};
  img.SetDirectionCosines(cosines);
  img.SetPixelFormat(gdcm::PixelFormat(gdcm::PixelFormat::UINT16));
  img.SetPhotometricInterpretation(gdcm::PhotometricInterpretation::MONOCHROME2);
  std::string wide;
  for (char c : bytes) {
    const std::uint16_t v = static_cast<unsigned char>(c);
    wide.append(reinterpret_cast<const char*>(&v), 2);
  }
  gdcm::DataElement pixels(gdcm::Tag(0x7fe0, 0x0010));
  pixels.SetByteValue(wide.data(), static_cast<std::uint32_t>(wide.size()));
  img.SetDataElement(pixels);
  gdcm::DataSet& ds = writer.GetFile().GetDataSet();
  insertText(ds, gdcm::Tag(0x0008, 0x0060), "MR");
  insertText(ds, gdcm::Tag(0x0008, 0x0016), gdcm::UIDs::GetUIDString(gdcm::UIDs::MRImageStorage));
  insertText(ds, gdcm::Tag(0x0020, 0x000e), spec.series);
  if (!spec.temporal.empty()) {
    insertText(ds, gdcm::Tag(0x0020, 0x0100), spec.temporal);
  }
  writer.SetFileName(file.string().c_str());
  return writer.Write();
}

}  // namespace tfs::test
