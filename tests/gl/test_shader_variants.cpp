// Every shader variant a render can reach compiles and links here (a broken combination of
// switches is met by this test, not by a user), and the key rules keep the variants few.
#include <chrono>
#include <cstdio>
#include <exception>

#include "renderer/gpu/program_cache.h"
#include "renderer/render/frame_uniforms.h"
#include "renderer/render/shader_variant.h"
#include "tests/gl/gl_test_support.h"

namespace tfs::test {
namespace {

class ShaderVariants : public GlTest {};

// The sweep is split into shards, each a ctest test of its own: they run in parallel, each stays
// well inside a timeout on a loaded machine, and each program is deleted once it has linked (a
// driver keeps every live program's code: holding all of them took gigabytes).
constexpr int kVariantShards = 8;

class ShaderVariantShard : public GlTest, public ::testing::WithParamInterface<int> {};

TEST_P(ShaderVariantShard, EveryCheckedVariantCompilesAndLinks) {
  const auto keys = shaderKeysToCheck();
  const auto start = std::chrono::steady_clock::now();
  std::size_t built = 0;
  for (std::size_t i = static_cast<std::size_t>(GetParam()); i < keys.size(); i += kVariantShards) {
    try {
      const gl::Program program = buildRaycastProgram(keys[i]);
      GLint linked = GL_FALSE;
      glGetProgramiv(program.id(), GL_LINK_STATUS, &linked);
      EXPECT_EQ(linked, GL_TRUE) << describeShaderKey(keys[i]);
      built += linked == GL_TRUE ? 1 : 0;
    } catch (const std::exception& e) {
      ADD_FAILURE() << describeShaderKey(keys[i]) << ": " << e.what();
    }
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("shard %d of %d: %zu of %zu variants compiled in %.1f s\n", GetParam(),
              kVariantShards, built, keys.size(), seconds);
  EXPECT_GT(built, 0u);
}

INSTANTIATE_TEST_SUITE_P(Shards, ShaderVariantShard, ::testing::Range(0, kVariantShards));

TEST_F(ShaderVariants, TheFrameBlockMatchesItsMirror) {
  // The driver's offsets of the std140 block are the C++ mirror's, member by member.
  ShaderInputs bricked;
  bricked.bricked = true;
  for (const ShaderInputs& in : {ShaderInputs{}, bricked}) {
    const GLuint p = caster_->buildVariant(shaderKey(in));
    const GLuint block = glGetProgramResourceIndex(p, GL_UNIFORM_BLOCK, "Frame");
    ASSERT_NE(block, GL_INVALID_INDEX);
    const GLenum sizeProp = GL_BUFFER_DATA_SIZE;
    GLint size = 0;
    glGetProgramResourceiv(p, GL_UNIFORM_BLOCK, block, 1, &sizeProp, 1, nullptr, &size);
    EXPECT_EQ(size, static_cast<GLint>(sizeof(FrameUniforms)));
    for (const FrameMember& m : kFrameMembers) {
      const GLuint index = glGetProgramResourceIndex(p, GL_UNIFORM, m.name);
      ASSERT_NE(index, GL_INVALID_INDEX) << m.name;
      const GLenum offsetProp = GL_OFFSET;
      GLint offset = -1;
      glGetProgramResourceiv(p, GL_UNIFORM, index, 1, &offsetProp, 1, nullptr, &offset);
      EXPECT_EQ(offset, static_cast<GLint>(m.offset)) << m.name;
    }
  }
}

TEST(ShaderKeys, SwitchesThatCannotMatterAreOff) {
  ShaderInputs mip;
  mip.mip = true;
  ShaderInputs mipShaded = mip;
  mipShaded.shading = true;
  mipShaded.backToFront = true;
  mipShaded.preIntegrated = true;
  EXPECT_EQ(shaderKey(mip), shaderKey(mipShaded)) << "MIP neither shades nor composites";
  ShaderInputs btf;
  btf.backToFront = true;
  ShaderInputs btfTerminating = btf;
  btfTerminating.earlyTermination = true;
  btfTerminating.skipping = true;
  EXPECT_EQ(shaderKey(btf), shaderKey(btfTerminating)) << "back-to-front cannot terminate early";
  ShaderInputs unit;
  unit.unitExact = true;
  EXPECT_NE(shaderKey(unit), shaderKey(ShaderInputs{})) << "an exact texture unit is used";
  unit.bricked = true;
  ShaderInputs bricked;
  bricked.bricked = true;
  EXPECT_EQ(shaderKey(unit), shaderKey(bricked)) << "bricks filter in the shader";
  ShaderInputs factors;
  factors.labelFactors = true;
  EXPECT_EQ(shaderKey(factors), shaderKey(ShaderInputs{})) << "opacity factors need labels";
  factors.labels = true;
  ShaderInputs labels;
  labels.labels = true;
  EXPECT_NE(shaderKey(factors), shaderKey(labels));
  EXPECT_NE(describeShaderKey(shaderKey(factors)).find("LABEL_FACTORS"), std::string::npos);
  EXPECT_TRUE(keyUsesPreIntegration(shaderKey([] {
    ShaderInputs pre;
    pre.preIntegrated = true;
    return pre;
  }())));
}

TEST(ShaderKeys, TheCheckedSetHoldsEveryShapingCombination) {
  const auto keys = shaderKeysToCheck();
  // 86 reachable combinations of the shaping switches, twice (independent switches off, on),
  // with the single-switch and atlas variants, the 2D classification's and the shadows'; the exact
  // count guards the rules in shaderKey.
  std::size_t gradient = 0;
  std::size_t shadows = 0;
  std::size_t volumeShadows = 0;
  std::size_t lightPasses = 0;
  std::size_t labelled = 0;
  std::size_t labelledPasses = 0;
  std::size_t factors = 0;
  std::size_t mixed = 0;
  std::size_t paged = 0;
  for (const std::uint32_t key : keys) {
    const std::string d = describeShaderKey(key);
    if (d.find("PAGED") != std::string::npos) {
      EXPECT_EQ(d.find("SKIPPING"), std::string::npos) << "a streamed volume is not skipped";
      EXPECT_EQ(d.find("BRICKED"), std::string::npos) << d;
      ++paged;
      continue;
    }
    if (d.find("MIX_CHANNELS") != std::string::npos) {
      ++mixed;
      continue;
    }
    if (d.find("LABELS") != std::string::npos) {
      EXPECT_EQ(d.find("LIGHT_PASS") != std::string::npos, keyIsLightPass(key)) << d;
      (keyIsLightPass(key) ? labelledPasses : labelled) += 1;
      factors += d.find("LABEL_FACTORS") != std::string::npos ? 1 : 0;
      continue;
    }
    const bool lit = d.find("SHADOWS") != std::string::npos;
    const bool pass = d.find("LIGHT_PASS") != std::string::npos;
    const bool volume = d.find("SHADOW_VOLUME") != std::string::npos;
    EXPECT_EQ(pass, keyIsLightPass(key)) << d;
    EXPECT_EQ(volume, keyUsesLightVolume(key)) << d;
    lightPasses += pass ? 1 : 0;
    volumeShadows += volume ? 1 : 0;
    shadows += lit && !pass && !volume ? 1 : 0;
    gradient += !lit && d.find("GRADIENT_TF") != std::string::npos ? 1 : 0;
  }
  // (shading × order, skipping front-to-back only: 6; MIP, which folds them: 1) × bricks × floats.
  EXPECT_EQ(gradient, 7u * 2u * 2u);
  // Shadows: shading × order × 2D classification × bricks × inverse crop.
  EXPECT_EQ(shadows, 32u);
  // The light volume: shading × order × 2D classification × near samples; its pass: 2D
  // classification × bricks
  // × inverse crop × floats.
  EXPECT_EQ(volumeShadows, 16u);
  EXPECT_EQ(lightPasses, 16u);
  // Labels: (front-to-back: associated with skipping on or off, or not associated; back-to-front:
  // associated or not) × shading × 2D classification × bricks = 40, MIP × 2D classification ×
  // bricks = 4, pre-integrated 1, exact shadows 1, the light volume × 2D classification × bricks
  // 4; and those 4 light passes. With opacity factors: (1D, 2D) × (composite, MIP), pre-integrated,
  // the light volume, and its light pass.
  EXPECT_EQ(labelled, 50u + 6u);
  EXPECT_EQ(labelledPasses, 4u + 1u);
  EXPECT_EQ(factors, 7u);
  // The physical mix of three further channels: shading × labels × (front-to-back: associated
  // with skipping on or off, or not; back-to-front: associated or not) = 20, one and two
  // channels over the default, three with the independent switches on, shaded or not, and a
  // fused channel shaded or not in both orders, and the packed texture with shading, order and
  // filtering.
  EXPECT_EQ(mixed, 20u + 2u + 2u + 4u + 8u);
  // A streamed volume: (shading × order × pre-integration = 8, MIP 1) × floats × filtering,
  // and the independent switches all on.
  EXPECT_EQ(paged, 9u * 2u * 2u + 1u);
  const std::size_t lit =
      shadows + volumeShadows + lightPasses + labelled + labelledPasses + mixed + paged;
  EXPECT_GE(keys.size(), 2u * 86u + gradient + lit);
  EXPECT_LE(keys.size(), 2u * 86u + 16u + gradient + lit);
  for (const std::uint32_t key : keys) {
    EXPECT_NE(shaderDefines(key).find("#define ATLASES"), std::string::npos);
  }
  EXPECT_NE(describeShaderKey(shaderKey(ShaderInputs{})).find("ASSOCIATED"), std::string::npos);
}

}  // namespace
}  // namespace tfs::test
