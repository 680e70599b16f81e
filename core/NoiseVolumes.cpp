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
    const glm::vec3 f0 = glm::floor(u);
    const glm::vec3 t = u - f0;
    const int x0 = int(f0.x) & (kSide - 1), y0 = int(f0.y) & (kSide - 1), z0 = int(f0.z) & (kSide - 1);
    const int x1 = (x0 + 1) & (kSide - 1), y1 = (y0 + 1) & (kSide - 1), z1 = (z0 + 1) & (kSide - 1);
    const float* d = data_[size_t(volume)].data();
    auto at = [d](int x, int y, int z) { return d + ((z * kSide + y) * kSide + x) * 4; };
    glm::vec4 r;
    for (int c = 0; c < 4; ++c) {
        const float c00 = at(x0, y0, z0)[c] + (at(x1, y0, z0)[c] - at(x0, y0, z0)[c]) * t.x;
        const float c10 = at(x0, y1, z0)[c] + (at(x1, y1, z0)[c] - at(x0, y1, z0)[c]) * t.x;
        const float c01 = at(x0, y0, z1)[c] + (at(x1, y0, z1)[c] - at(x0, y0, z1)[c]) * t.x;
        const float c11 = at(x0, y1, z1)[c] + (at(x1, y1, z1)[c] - at(x0, y1, z1)[c]) * t.x;
        const float c0 = c00 + (c10 - c00) * t.y;
        const float c1 = c01 + (c11 - c01) * t.y;
        r[c] = c0 + (c1 - c0) * t.z;
    }
    return r;
}

} // namespace strata
