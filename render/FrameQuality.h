#pragma once
// How much of a frame's quality to spend, GL-free. The viewport's frame budget (FrameBudget.h) lowers it
// while something moves; exports and goldens always draw at full quality.

#include <glm/vec2.hpp>

namespace strata::render {

struct FrameQuality {
    // The scene's pixels per display pixel: the caller sizes the scene by it and present() upscales.
    float scale = 1.0f;
    int samples = 4;  // multisampling of the scene target (1: none)
    int layerCap = 0; // parallax layers at most (marching and self-shadowing); 0: the project's own
    // Draw the terrain's coarse mesh (the progressive rebuild's first stage) where the renderer has one:
    // on a software renderer the vertices alone of the full mesh can cost more than the budget.
    bool coarseMesh = false;

    bool operator==(const FrameQuality&) const = default;
    static FrameQuality full() { return {}; }
    bool isFull() const { return *this == full(); }
};

// The scene's size for a display of `display` pixels at `scale`: at least one pixel a side.
glm::ivec2 sceneSize(glm::ivec2 display, float scale);

// The layer counts a frame draws with: the project's, capped by the quality (minimum kept <= maximum).
struct LayerRange {
    int minLayers, maxLayers;
};
LayerRange cappedLayers(int minLayers, int maxLayers, int layerCap);

} // namespace strata::render
