// A document on a built-in synthetic volume with its default ramp: what the controllers' tests
// start from.
#pragma once

#include <memory>
#include <string>

#include "app/document.h"
#include "renderer/volume/synthetic.h"

namespace tfs::test {

inline app::Document documentOf(const std::string& spec) {
  app::Document doc;
  doc.volume = std::make_shared<Volume>(makeSynthetic(spec));
  doc.volumeSpec = spec;
  doc.tf = TransferFunction::defaultRamp(doc.volume->range[0], doc.volume->range[1]);
  return doc;
}

}  // namespace tfs::test
