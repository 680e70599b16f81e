#pragma once
// A CPU reference of shaders/parallax.glsl: the same techniques, step for step, over a height image
// sampled the way GL samples a GL_LINEAR, GL_REPEAT texture at level 0. Tests render the shader's
// shifted uv into a float target and compare it with this (tests/render/ParallaxParityTest.cpp).

#include "ProjectSettings.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <vector>

namespace strata {

struct HeightImage {
    int width = 0;
    int height = 0;
    std::vector<float> texels; // row-major from v = 0, 1 = the top of the relief
    // Bilinear between texel centres, wrapping at the edges (GL_LINEAR, GL_REPEAT, level 0).
    float sample(glm::vec2 uv) const;
};

struct ParallaxResult {
    glm::vec2 uv;  // where the eye ray meets the relief (the unshifted uv for colour and normal mapping)
    float depth{}; // below the surface there, 0..1
};

struct ParallaxInputs {
    ParallaxTechnique technique{};
    float heightFactor{};
    int minLayers{};
    int maxLayers{};
};

// `view`: the unit vector towards the eye in the tangent frame (x along u, y along v, z out).
ParallaxResult parallaxUv(const HeightImage& height, glm::vec2 uv, glm::vec3 view, const ParallaxInputs& in);

// Soft self-shadowing from the point found (1 = lit); `light` the unit vector towards the light.
float parallaxShadow(const HeightImage& height, glm::vec2 uv, glm::vec3 light, float depth,
                     const ParallaxInputs& in);

// Layers marched at this view angle: from maxLayers at grazing angles to minLayers head on.
int parallaxLayerCount(glm::vec3 direction, int minLayers, int maxLayers);

// Below this view.z the view is so grazing that offsets explode (the shader's kStrataMinViewZ).
inline constexpr float kParallaxMinViewZ = 0.08f;
// The most layers any march takes (the shader's loop bound).
inline constexpr int kParallaxMaxSteps = 256;

} // namespace strata
