// The shared cache of shader variants.
#include "renderer/gpu/program_cache.h"

#include <string>
#include <string_view>

#include "renderer/core/resources.h"
#include "renderer/render/shader_variant.h"

namespace tfs {

gl::Program buildRaycastProgram(std::uint32_t key) {
  const std::string_view source = resource("raycast.frag");
  const auto eol = source.find('\n');  // after "#version 450 core"
  std::string text(source.substr(0, eol + 1));
  text += shaderDefines(key);
  text += "#line 2\n";
  text += source.substr(eol + 1);
  if (keyIsLightPass(key)) {
    return gl::buildComputeProgram("light pass (" + describeShaderKey(key) + ")", text);
  }
  return gl::buildProgram("raycast.frag (" + describeShaderKey(key) + ")",
                          resource("fullscreen.vert"), text);
}

GLuint ProgramCache::get(std::uint32_t key) {
  const std::lock_guard<std::mutex> lock(mutex_);
  auto it = programs_.find(key);
  if (it == programs_.end()) {
    it = programs_.emplace(key, buildRaycastProgram(key)).first;
  }
  return it->second.id();
}

void ProgramCache::prepare(std::span<const std::uint32_t> keys) {
  for (const std::uint32_t key : keys) {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (programs_.count(key) != 0) {
        continue;
      }
    }
    gl::Program p = buildRaycastProgram(key);
    glFinish();  // linked before another context of the share group uses it
    const std::lock_guard<std::mutex> lock(mutex_);
    programs_.emplace(key, std::move(p));  // a program built meanwhile by get() stays
  }
}

std::size_t ProgramCache::size() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return programs_.size();
}

}  // namespace tfs
