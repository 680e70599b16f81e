#include "MipChain.h"

#include <algorithm>
#include <cstddef>

namespace strata::render {

std::vector<float> halveLevel(const float* src, int width, int height, int channels, bool flipRows, int& outWidth,
                              int& outHeight)
{
    outWidth = std::max(width / 2, 1);
    outHeight = std::max(height / 2, 1);
    std::vector<float> out(size_t(outWidth) * size_t(outHeight) * size_t(channels));
    const size_t rowFloats = size_t(width) * size_t(channels);
    // A one-pixel side is averaged with itself: the box is then 1x2 or 2x1.
    const int dx = width > 1 ? 1 : 0, dy = height > 1 ? 1 : 0;
    for (int y = 0; y < outHeight; ++y) {
        // Output row y (bottom-up) comes from source rows 2y and 2y + 1 in OpenGL's order.
        int r0 = 2 * y, r1 = 2 * y + dy;
        if (flipRows) {
            r0 = height - 1 - r0;
            r1 = height - 1 - r1;
        }
        const float* a = src + size_t(r0) * rowFloats;
        const float* b = src + size_t(r1) * rowFloats;
        float* o = out.data() + size_t(y) * size_t(outWidth) * size_t(channels);
        for (int x = 0; x < outWidth; ++x) {
            const size_t p0 = size_t(2 * x) * size_t(channels), p1 = size_t(2 * x + dx) * size_t(channels);
            for (int c = 0; c < channels; ++c)
                o[size_t(x) * size_t(channels) + size_t(c)] = 0.25f * (a[p0 + size_t(c)] + a[p1 + size_t(c)] +
                                                                       b[p0 + size_t(c)] + b[p1 + size_t(c)]);
        }
    }
    return out;
}

} // namespace strata::render
