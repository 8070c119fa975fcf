// Volume textures: formats, whole and bricked uploads; see volume_texture.h.
#include "renderer/gpu/volume_texture.h"

#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "renderer/core/error.h"

namespace tfs {

bool textureUnitFiltersExactly() {
  if (const char* forced = std::getenv("TFS_TEXTURE_FILTERING"); forced != nullptr) {
    return std::string(forced) == "unit";  // "shader": the shader's own trilinear
  }
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  // Measured (GpuVsCpu.*, tfstudio probe): llvmpipe filters 16-bit and float textures in float,
  // within 2e-4 of the double-precision reference, as the shader's own trilinear does.
  return renderer != nullptr &&
         std::string_view(renderer).find("llvmpipe") != std::string_view::npos;
}

namespace {
// The texture format a volume is stored in, and texel value -> stored value.
struct TexelFormat {
  GLenum internal = GL_R8;
  GLenum type = GL_UNSIGNED_BYTE;
  double scale = 1.0;
};

TexelFormat texelFormat(VoxelType t, bool bricked) {
  switch (t) {
    case VoxelType::UInt8:
      // Where the texture unit filters at full precision, a 16-bit copy (c * 257 / 65535 =
      // c / 255: the same texel values) lets it filter exactly; R8 results are rounded to 8 bits.
      // Bricks are always filtered in the shader (texelFetch of R8 is exact): R8 then.
      return {textureUnitFiltersExactly() && !bricked ? GLenum(GL_R16) : GLenum(GL_R8),
              GL_UNSIGNED_BYTE, 255.0};
    case VoxelType::UInt16:
      return {GL_R16, GL_UNSIGNED_SHORT, 65535.0};
    case VoxelType::Int16:
      // Signed normalised: c / 32767 (−32768 clamps to −1, one unit off at the very bottom).
      return {GL_R16_SNORM, GL_SHORT, 32767.0};
    case VoxelType::Float32:
      return {GL_R32F, GL_FLOAT, 1.0};
  }
  return {};
}

gl::Texture allocateVolumeTexture(const TexelFormat& f, const std::array<int, 3>& size) {
  gl::Texture tex = gl::createTexture(GL_TEXTURE_3D);
  const GLuint id = tex.id();
  glTextureStorage3D(id, 1, f.internal, size[0], size[1], size[2]);
  glTextureParameteri(id, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(id, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R}) {
    glTextureParameteri(id, wrap, GL_CLAMP_TO_EDGE);
  }
  return tex;
}

// Each brick straight from the volume's storage (the unpack state picks its rows): no copy.
// Gives the pages of voxels [0, upto) back to the system once they are uploaded, for a caller
// that consumes the volume: the process then never holds the voxels and (on llvmpipe, whose
// textures live in process memory) the texture whole at once. Only whole pages inside the buffer
// (never its allocator's header), only for buffers of 64 MiB and more; they read as zeros after.
class PageRelease {
 public:
  PageRelease(const Volume& volume, bool on)
      : base_(const_cast<std::uint8_t*>(volume.data.data())),
        size_(volume.data.size()),
        on_(on && volume.data.size() >= (std::size_t{64} << 20)),
        page_(static_cast<std::size_t>(sysconf(_SC_PAGESIZE))),
        misalign_(reinterpret_cast<std::uintptr_t>(base_) % page_),
        done_((page_ - misalign_) % page_) {}
  void upTo(std::size_t bytes) {
    if (!on_) {
      return;
    }
    glFinish();  // the GL has read them (llvmpipe copies at once; a GPU driver may not)
    // Offsets from base_ of the page boundaries at or below base_ + bytes.
    const std::size_t end = (misalign_ + std::min(bytes, size_)) / page_ * page_ - misalign_;
    if (end > done_ && end <= size_) {
      madvise(base_ + done_, end - done_, MADV_DONTNEED);
      done_ = end;
    }
  }

 private:
  std::uint8_t* base_;
  std::size_t size_;
  bool on_;
  std::size_t page_;
  std::size_t misalign_;
  std::size_t done_;  ///< pages below this offset are released
};

void uploadWhole(const Volume& volume, const TexelFormat& f, GLuint id, PageRelease& release) {
  const auto sliceBytes = static_cast<std::size_t>(volume.dims[0]) *
                          static_cast<std::size_t>(volume.dims[1]) * voxelSize(volume.type);
  // In slabs of about 64 MiB, so that each can be released once the GL has it.
  const int slab = static_cast<int>(
      std::clamp<std::size_t>((std::size_t{64} << 20) / std::max<std::size_t>(sliceBytes, 1), 1,
                              static_cast<std::size_t>(volume.dims[2])));
  for (int z = 0; z < volume.dims[2]; z += slab) {
    const int n = std::min(slab, volume.dims[2] - z);
    glTextureSubImage3D(id, 0, 0, 0, z, volume.dims[0], volume.dims[1], n, GL_RED, f.type,
                        volume.data.data() + static_cast<std::size_t>(z) * sliceBytes);
    release.upTo(static_cast<std::size_t>(z + n) * sliceBytes);
  }
}

void uploadBricks(const Volume& volume, const TexelFormat& f, const BrickLayout& layout,
                  const std::function<GLuint(int)>& atlases, PageRelease& release) {
  const std::size_t voxel = voxelSize(volume.type);
  const auto sliceBytes =
      static_cast<std::size_t>(volume.dims[0]) * static_cast<std::size_t>(volume.dims[1]) * voxel;
  glPixelStorei(GL_UNPACK_ROW_LENGTH, volume.dims[0]);
  glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, volume.dims[1]);
  for (int bz = 0; bz < layout.grid[2]; ++bz) {
    for (int by = 0; by < layout.grid[1]; ++by) {
      for (int bx = 0; bx < layout.grid[0]; ++bx) {
        const std::array<int, 3> b{bx, by, bz};
        const auto n = layout.brickVoxels(b, volume.dims);
        int atlas = 0;
        std::array<int, 3> origin{};
        layout.place(b, atlas, origin);
        glPixelStorei(GL_UNPACK_SKIP_PIXELS, bx * layout.brick);
        glPixelStorei(GL_UNPACK_SKIP_ROWS, by * layout.brick);
        const std::uint8_t* slab =
            volume.data.data() + static_cast<std::size_t>(bz * layout.brick) * sliceBytes;
        glTextureSubImage3D(atlases(atlas), 0, origin[0], origin[1], origin[2], n[0], n[1], n[2],
                            GL_RED, f.type, slab);
      }
    }
    // The slices below the next layer of bricks are uploaded (its first slice is their apron).
    release.upTo(static_cast<std::size_t>((bz + 1) * layout.brick) * sliceBytes);
  }
  for (GLenum p :
       {GL_UNPACK_ROW_LENGTH, GL_UNPACK_IMAGE_HEIGHT, GL_UNPACK_SKIP_PIXELS, GL_UNPACK_SKIP_ROWS}) {
    glPixelStorei(p, 0);
  }
}
}  // namespace

VolumeTexture makeVolumeTexture(const Volume& volume, int maxBrick) {
  return uploadVolume(volume, maxBrick, false);
}

VolumeTexture uploadVolume(const Volume& volume, int maxBrick, bool releaseUploaded) {
  if (volume.data.size() < volume.byteSize()) {
    throw InputError(volume.source + ": holds " + std::to_string(volume.data.size()) +
                     " bytes of voxels where its size needs " + std::to_string(volume.byteSize()));
  }
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &maxSize);
  TexelFormat f = texelFormat(volume.type, false);
  // The GL's own answer to "could it allocate this?" (llvmpipe caps one texture near 1 GiB).
  const TextureFits fits = [&f, maxSize](const std::array<int, 3>& n) {
    if (n[0] > maxSize || n[1] > maxSize || n[2] > maxSize) {
      return false;
    }
    glTexImage3D(GL_PROXY_TEXTURE_3D, 0, static_cast<GLint>(f.internal), n[0], n[1], n[2], 0,
                 GL_RED, f.type, nullptr);
    GLint width = 0;
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_3D, 0, GL_TEXTURE_WIDTH, &width);
    return width != 0;
  };
  VolumeTexture out;
  out.scale = f.scale;
  out.dims = volume.dims;
  out.type = volume.type;
  out.layout = planBricks(volume.dims, maxSize, maxBrick, fits, volume.source);
  if (out.layout.bricked && texelFormat(volume.type, true).internal != f.internal) {
    f = texelFormat(volume.type, true);
    out.layout = planBricks(volume.dims, maxSize, out.layout.brick, fits, volume.source);
  }
  if (out.layout.bricked && releaseUploaded && maxBrick <= 0 &&
      volume.byteSize() >= (std::size_t{512} << 20)) {
    // Consumed as it goes up: bricks of 128 and atlases of at most a seventh of the volume, so
    // that the slabs sent are given back before the next atlas is made (on llvmpipe the peak is
    // then about the voxels plus one atlas).
    const double cap = std::ceil(static_cast<double>(volume.voxelCount()) / 7.0);
    const TextureFits capped = [&fits, cap](const std::array<int, 3>& n) {
      return static_cast<double>(n[0]) * n[1] * n[2] <= cap && fits(n);
    };
    out.layout = planBricks(volume.dims, maxSize, 128, capped, volume.source);
  }
  const std::uint64_t texel = f.internal == GL_R8 ? 1 : (f.internal == GL_R32F ? 4 : 2);
  out.bytes = texel * (out.layout.bricked ? out.layout.storedVoxels()
                                          : static_cast<std::uint64_t>(volume.voxelCount()));
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  PageRelease release(volume, releaseUploaded);
  if (!out.layout.bricked) {
    out.texture = allocateVolumeTexture(f, volume.dims);
    uploadWhole(volume, f, out.texture.id(), release);
  } else {
    // Each atlas is allocated when its first brick arrives (llvmpipe fills a texture's memory
    // when it is made): the voxels uploaded before it are released by then.
    out.atlases.resize(static_cast<std::size_t>(out.layout.atlases - 1));
    const auto atlas = [&](int a) {
      gl::Texture& t = a == 0 ? out.texture : out.atlases[static_cast<std::size_t>(a - 1)];
      if (!t) {
        t = allocateVolumeTexture(f, out.layout.atlasSize(a));
      }
      return t.id();
    };
    uploadBricks(volume, f, out.layout, atlas, release);
  }
  const std::string err = gl::pendingErrors();
  if (!err.empty()) {
    throw InputError(volume.source + ": volume upload failed (" + err +
                     "): " + std::to_string(volume.byteSize() >> 20) +
                     " MiB may be more than the GPU can hold");
  }
  // Done before returning: another context that shares this texture may use it at once.
  glFinish();
  return out;
}

VolumeTexture makePackedTexture(const Volume& volume) {
  VolumeTexture out;
  const int count = volume.channelCount();
  if (count < 2) {
    return out;
  }
  for (const Volume& c : volume.channels) {
    if (c.type != volume.type || !sameGrid(c, volume) || c.data.size() < c.byteSize()) {
      return out;
    }
  }
  if (volume.data.size() < volume.byteSize()) {
    return out;
  }
  const TexelFormat one = texelFormat(volume.type, false);
  GLenum internal = GL_RGBA16;
  switch (one.internal) {
    case GL_R8:
      internal = GL_RGBA8;
      break;
    case GL_R16_SNORM:
      internal = GL_RGBA16_SNORM;
      break;
    case GL_R32F:
      internal = GL_RGBA32F;
      break;
    default:
      internal = GL_RGBA16;
  }
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &maxSize);
  const auto& n = volume.dims;
  if (n[0] > maxSize || n[1] > maxSize || n[2] > maxSize) {
    return out;
  }
  glTexImage3D(GL_PROXY_TEXTURE_3D, 0, static_cast<GLint>(internal), n[0], n[1], n[2], 0, GL_RGBA,
               one.type, nullptr);
  GLint width = 0;
  glGetTexLevelParameteriv(GL_PROXY_TEXTURE_3D, 0, GL_TEXTURE_WIDTH, &width);
  if (width == 0) {
    return out;
  }
  const std::size_t size = voxelSize(volume.type);
  const std::size_t voxels = volume.voxelCount();
  const auto sliceVoxels = static_cast<std::size_t>(n[0]) * static_cast<std::size_t>(n[1]);
  out.texture = allocateVolumeTexture({internal, one.type, one.scale}, n);
  out.scale = one.scale;
  out.bytes = static_cast<std::uint64_t>(voxels) * 4 * (internal == GL_RGBA8 ? 1 : 2) *
              (internal == GL_RGBA32F ? 2 : 1);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  // A slab of slices at a time, interleaved here: no second copy of the whole volume.
  std::vector<std::uint8_t> slab;
  const int slices = static_cast<int>(std::clamp<std::size_t>(
      (std::size_t{32} << 20) / std::max<std::size_t>(sliceVoxels * 4 * size, 1), 1,
      static_cast<std::size_t>(n[2])));
  for (int z = 0; z < n[2]; z += slices) {
    const int m = std::min(slices, n[2] - z);
    const std::size_t first = static_cast<std::size_t>(z) * sliceVoxels;
    const std::size_t count4 = static_cast<std::size_t>(m) * sliceVoxels;
    slab.assign(count4 * 4 * size, 0);
    for (int k = 0; k < count; ++k) {
      const std::uint8_t* from = volume.channel(k).data.data() + first * size;
      for (std::size_t i = 0; i < count4; ++i) {
        std::memcpy(slab.data() + (i * 4 + static_cast<std::size_t>(k)) * size, from + i * size,
                    size);
      }
    }
    glTextureSubImage3D(out.texture.id(), 0, 0, 0, z, n[0], n[1], m, GL_RGBA, one.type,
                        slab.data());
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glFinish();
  return out;
}

VolumeTexture makeAtlasTexture(VoxelType type, const std::array<int, 3>& size) {
  const TexelFormat f = texelFormat(type, true);
  VolumeTexture out;
  out.texture = allocateVolumeTexture(f, size);
  out.scale = f.scale;
  const std::uint64_t texel = f.internal == GL_R8 ? 1 : (f.internal == GL_R32F ? 4 : 2);
  out.bytes = texel * static_cast<std::uint64_t>(size[0]) * static_cast<std::uint64_t>(size[1]) *
              static_cast<std::uint64_t>(size[2]);
  gl::checkErrors("brick atlas allocation");
  return out;
}

bool refillVolumeTexture(VolumeTexture& texture, const Volume& volume) {
  if (!texture.texture || texture.layout.bricked || texture.dims != volume.dims ||
      texture.type != volume.type || volume.data.size() < volume.byteSize()) {
    return false;
  }
  const TexelFormat f = texelFormat(volume.type, false);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  PageRelease keep(volume, false);
  uploadWhole(volume, f, texture.texture.id(), keep);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  return gl::pendingErrors().empty();
}

void uploadVoxels(GLuint texture, VoxelType type, const std::array<int, 3>& at,
                  const std::array<int, 3>& size, const void* voxels) {
  const TexelFormat f = texelFormat(type, true);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTextureSubImage3D(texture, 0, at[0], at[1], at[2], size[0], size[1], size[2], GL_RED, f.type,
                      voxels);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
}

}  // namespace tfs
