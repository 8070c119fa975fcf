// GL faults: a shader that does not build says why (its info log), and a
// volume that cannot be uploaded is refused with the reason named while the previous one stays.
#include <gtest/gtest.h>

#include "gl_test_support.h"
#include "renderer/core/error.h"
#include "renderer/gpu/gl.h"
#include "renderer/volume/synthetic.h"

namespace tfs::test {
namespace {

class Faults : public GlTest {};

TEST_F(Faults, ABrokenShaderReportsItsInfoLog) {
  const char* vs = "#version 450 core\nvoid main() { gl_Position = vec4(0.0); }\n";
  const char* fs = "#version 450 core\nout vec4 c;\nvoid main() { c = undefinedThing; }\n";
  try {
    gl::buildProgram("injected", vs, fs);
    FAIL() << "a broken fragment shader built";
  } catch (const GlError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("injected"), std::string::npos) << m;
    EXPECT_NE(m.find("undefinedThing"), std::string::npos) << "the info log names the error: " << m;
  }
  EXPECT_EQ(gl::pendingErrors(), "");
}

TEST_F(Faults, AVolumeThatCannotBeUploadedIsRefusedAndThePreviousOneStays) {
  const Volume good = makeSynthetic("synthetic:marschner-lobb:16");
  const TransferFunction tf = marschnerLobbBand();
  const RenderSettings settings;
  const Camera camera;
  const Image before = render(good, tf, settings, camera, 32, 32);
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &maxSize);
  // Wider than the texture limit: once refused, now bricked (test_bricks.cpp renders such one).
  // With fewer voxels than its size says it is refused before the GL reads past them.
  Volume wide;
  wide.source = "wide.nrrd";
  wide.dims = {maxSize + 1, 2, 2};
  wide.data.assign(static_cast<std::size_t>(maxSize) + 1, 7);
  wide.updateRange();
  try {
    caster_->setVolume(wide);
    FAIL() << "a volume with fewer voxels than its size was accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("wide.nrrd"), std::string::npos) << m;
    EXPECT_NE(m.find(std::to_string(wide.byteSize())), std::string::npos)
        << "names the size: " << m;
  }
  EXPECT_EQ(gl::pendingErrors(), "");
  // The caster still holds the good volume: the same image without a new upload.
  RenderSettings again = settings;
  gl::OffscreenTarget target(32, 32);
  caster_->render(tf, again, camera, {target.framebuffer(), 0, 0, 32, 32}, true);
  const std::vector<float> after = target.readPixels();
  ASSERT_EQ(after.size(), before.rgba.size());
  double diff = 0.0;
  for (std::size_t i = 0; i < after.size(); ++i) {
    diff = std::max(diff, static_cast<double>(std::abs(after[i] - before.rgba[i])));
  }
  EXPECT_LT(diff, 1e-6);
}

}  // namespace
}  // namespace tfs::test
