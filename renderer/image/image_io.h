// Writing rendered images with OpenImageIO: float formats linear, PNG as 8-bit without gamma.
#pragma once

#include <string>
#include <vector>

namespace tfs {

/// Writes RGBA floats given bottom row first (GL order) to `path`, top row first as files expect.
/// .exr/.tif/.tiff: 32-bit float RGBA, unclamped; other extensions (PNG, ...): 8-bit RGBA,
/// value * 255 rounded after clamping to [0,1]. Writes to a temporary name and renames, so a
/// failed write leaves no half file. Throws Error naming the file.
/// Throws InputError when no writer exists for the file name's format (checked before a render).
void checkImageWritable(const std::string& path);
void writeImage(const std::string& path, int width, int height, const std::vector<float>& rgba);

/// Reads an image as RGBA floats, bottom row first; missing channels filled (alpha = 1).
/// Throws Error naming the file.
std::vector<float> readImage(const std::string& path, int& width, int& height);

}  // namespace tfs
