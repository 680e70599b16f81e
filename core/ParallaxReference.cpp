#include "ParallaxReference.h"

#include <glm/common.hpp>

#include <algorithm>
#include <cmath>

namespace strata {

float HeightImage::sample(glm::vec2 uv) const
{
    const float x = uv.x * float(width) - 0.5f, y = uv.y * float(height) - 0.5f;
    const float fx = std::floor(x), fy = std::floor(y);
    const float tx = x - fx, ty = y - fy;
    auto wrap = [](int i, int n) { return ((i % n) + n) % n; };
    const int x0 = wrap(int(fx), width), x1 = wrap(int(fx) + 1, width);
    const int y0 = wrap(int(fy), height), y1 = wrap(int(fy) + 1, height);
    auto at = [&](int i, int j) { return texels[size_t(j) * size_t(width) + size_t(i)]; };
    return glm::mix(glm::mix(at(x0, y0), at(x1, y0), tx), glm::mix(at(x0, y1), at(x1, y1), tx), ty);
}

int parallaxLayerCount(glm::vec3 d, int minLayers, int maxLayers)
{
    return int(glm::mix(float(maxLayers), float(minLayers), std::clamp(std::abs(d.z), 0.0f, 1.0f)) + 0.5f);
}

ParallaxResult parallaxUv(const HeightImage& h, glm::vec2 uv, glm::vec3 view, const ParallaxInputs& in)
{
    using T = ParallaxTechnique;
    auto depthAt = [&](glm::vec2 p) { return 1.0f - h.sample(p); };
    if (in.technique < T::ParallaxOffset || in.heightFactor <= 0.0f) return {uv, 0.0f};
    const float vz = std::max(view.z, kParallaxMinViewZ);
    const glm::vec2 vxy(view.x, view.y);
    if (in.technique == T::ParallaxOffset || in.technique == T::ParallaxOffsetLimited) {
        const float depth = depthAt(uv);
        // Offset limiting (Welsh 2004) drops the division by view.z that explodes at grazing angles.
        const glm::vec2 shift = in.technique == T::ParallaxOffset ? vxy / vz : vxy;
        return {uv - shift * depth * in.heightFactor, depth};
    }
    const int layers = std::max(parallaxLayerCount(view, in.minLayers, in.maxLayers), 1);
    const float layerDepth = 1.0f / float(layers);
    const glm::vec2 delta = vxy / vz * in.heightFactor * layerDepth;
    glm::vec2 current = uv;
    float currentLayer = 0.0f;
    float currentDepth = depthAt(current);
    for (int i = 0; i < kParallaxMaxSteps && currentLayer < currentDepth; ++i) {
        current -= delta;
        currentLayer += layerDepth;
        currentDepth = depthAt(current);
    }
    if (in.technique == T::SteepParallax) return {current, currentLayer};
    // Occlusion mapping: the crossing between the last two layers, linearly (Tatarchuk 2006).
    const glm::vec2 previous = current + delta;
    const float after = currentDepth - currentLayer;
    const float before = depthAt(previous) - (currentLayer - layerDepth);
    const float w = after - before != 0.0f ? after / (after - before) : 0.0f;
    return {glm::mix(current, previous, w), glm::mix(currentLayer, currentLayer - layerDepth, w)};
}

float parallaxShadow(const HeightImage& h, glm::vec2 uv, glm::vec3 light, float depth,
                     const ParallaxInputs& in)
{
    if (light.z <= 0.0f) return 0.0f;
    if (depth <= 0.0f || in.heightFactor <= 0.0f) return 1.0f;
    const int layers = std::max(parallaxLayerCount(light, in.minLayers, in.maxLayers), 1);
    const float layerDepth = depth / float(layers);
    const glm::vec2 delta =
        glm::vec2(light.x, light.y) / std::max(light.z, kParallaxMinViewZ) * in.heightFactor * layerDepth;
    float blocked = 0.0f;
    glm::vec2 p = uv;
    float rayDepth = depth;
    for (int i = 1; i <= layers && i <= kParallaxMaxSteps; ++i) {
        p += delta;
        rayDepth -= layerDepth;
        const float above = rayDepth - (1.0f - h.sample(p));
        blocked = std::max(blocked, above * (1.0f - float(i) / float(layers)) * 8.0f);
    }
    return 1.0f - std::clamp(blocked, 0.0f, 1.0f);
}

} // namespace strata
