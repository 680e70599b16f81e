#pragma once
// A texture's mip levels made on the CPU, GL-free: each level a 2x2 box average of the one above, sizes
// halved with floor() as OpenGL's are (an odd last row or column is left out). llvmpipe makes each level
// of glGenerateMipmap with a draw of its blitter: ~40 ms a 512^2 texture on the 2-core VM, where these
// loops take a few; a hardware driver does either in no time.

#include <vector>

namespace strata::render {

// The level below `src` (`width` x `height`, `channels` floats a pixel, rows in memory order): rows are
// read bottom-up when `flipRows` (an image's top row first, as decoded), so that the result is in
// OpenGL's order (bottom row first) either way. At least one pixel a side.
std::vector<float> halveLevel(const float* src, int width, int height, int channels, bool flipRows, int& outWidth,
                              int& outHeight);

// Levels up to this size a side are made on the CPU: the first level below is a quarter of the image,
// a bounded extra while it is uploaded.
inline constexpr int kCpuMipMaxSide = 4096;

} // namespace strata::render
