#pragma once
// The images the terrain's triplanar projections sample, GL-free: what the texture loaders hand the
// renderer. A projection without a set (no such name in the project) draws with neutral stand-ins.

#include "TextureImage.h"

#include <array>
#include <memory>

namespace strata::render {

struct ProjectionImages {
    std::shared_ptr<const TextureImage> albedo, normal, height;
};

// In triplanarSlots() order: x, y-top, y-bottom, z (core/ProjectSettings.h).
using TriplanarImages = std::array<ProjectionImages, 4>;

} // namespace strata::render
