#include "NoiseVolumes.h"

#include <glm/common.hpp>

#include <cmath>

namespace strata {
namespace {

uint64_t splitmix64(uint64_t x)
{
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

} // namespace

float NoiseVolumes::generatorValue(uint32_t seed, int volume, int channel, int x, int y, int z)
{
    const uint64_t index = uint64_t((volume * 4 + channel) * kTexels + (z * kSide + y) * kSide + x);
    const uint64_t bits = splitmix64((uint64_t(seed) << 32) + index) >> 40; // top 24 bits, exact in float
    return float(bits) * (2.0f / 16777216.0f) - 1.0f;
}

NoiseVolumes::NoiseVolumes(uint32_t seed)
    : seed_(seed)
{
    for (int v = 0; v < kVolumes; ++v)
        for (int z = 0; z < kSide; ++z)
            for (int y = 0; y < kSide; ++y)
                for (int x = 0; x < kSide; ++x)
                    for (int c = 0; c < 4; ++c)
                        data_[size_t(v)][size_t((((z * kSide + y) * kSide + x) * 4) + c)] =
                            generatorValue(seed, v, c, x, y, z);
}

glm::vec4 NoiseVolumes::texel(int volume, int x, int y, int z) const
{
    const float* t = &data_[size_t(volume)][size_t(((z * kSide + y) * kSide + x) * 4)];
    return {t[0], t[1], t[2], t[3]};
}

glm::vec4 NoiseVolumes::sample(int volume, glm::vec3 p) const
{
    // GL_LINEAR: u = p * size - 0.5, blend the two texels around u, indices wrap (GL_REPEAT).
    const glm::vec3 u = p * float(kSide) - 0.5f;
    // floor by truncation and correction: std::floor is a library call without SSE4.1.
    auto ifloor = [](float x) {
        const int i = int(x);
        return i - int(float(i) > x);
    };
    const glm::ivec3 f0(ifloor(u.x), ifloor(u.y), ifloor(u.z));
    const glm::vec3 t = u - glm::vec3(f0);
    const int x0 = f0.x & (kSide - 1), y0 = f0.y & (kSide - 1), z0 = f0.z & (kSide - 1);
    const int x1 = (x0 + 1) & (kSide - 1), y1 = (y0 + 1) & (kSide - 1), z1 = (z0 + 1) & (kSide - 1);
    // Whole-texel (RGBA) lerps: the compiler keeps each in one SIMD register.
    const glm::vec4* d = reinterpret_cast<const glm::vec4*>(data_[size_t(volume)].data());
    auto at = [d](int x, int y, int z) { return d[(z * kSide + y) * kSide + x]; };
    const glm::vec4 c00 = glm::mix(at(x0, y0, z0), at(x1, y0, z0), t.x);
    const glm::vec4 c10 = glm::mix(at(x0, y1, z0), at(x1, y1, z0), t.x);
    const glm::vec4 c01 = glm::mix(at(x0, y0, z1), at(x1, y0, z1), t.x);
    const glm::vec4 c11 = glm::mix(at(x0, y1, z1), at(x1, y1, z1), t.x);
    return glm::mix(glm::mix(c00, c10, t.y), glm::mix(c01, c11, t.y), t.z);
}

} // namespace strata
