#pragma once
// A rendered frame in memory, both as the renderer's scene-linear output and through the view transform.
// Free of GL headers, so image I/O and widgets can include it.

#include <cstdint>
#include <vector>

namespace strata::render {

inline constexpr int kMaxImageSide = 8192;

struct RenderedImage {
    int width = 0;
    int height = 0;
    std::vector<uint16_t> sceneLinear; // RGBA half floats, rows top-down: for EXR
    std::vector<uint16_t> display;     // RGBA 16-bit, view transform applied, rows top-down: PNG/JPEG/TIFF
};

} // namespace strata::render
