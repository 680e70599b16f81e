#pragma once
// Four tileable 16^3 RGBA noise volumes, generated from the project seed, sampled with trilinear
// filtering and wrap addressing exactly as OpenGL samples a GL_REPEAT, GL_LINEAR 3-D texture with
// normalised coordinates (texel centres at (i + 0.5) / 16), so the CPU and the GPU agree.
//
// Generator (fixed; changing it changes every project's terrain): texel (x, y, z) of volume v, channel c,
// holds splitmix64(seed * 2^32 + ((v * 4 + c) * 4096 + (z * 16 + y) * 16 + x)) mapped to [-1, 1) through
// its top 24 bits. splitmix64 is Vigna's finaliser of java.util.SplittableRandom.

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <array>
#include <cstdint>

namespace strata {

class NoiseVolumes {
public:
    static constexpr int kSide = 16;
    static constexpr int kVolumes = 4;
    static constexpr int kTexels = kSide * kSide * kSide;

    explicit NoiseVolumes(uint32_t seed = 1);

    uint32_t seed() const { return seed_; }
    // Texels of one volume, x fastest, RGBA interleaved: what the GPU uploads as an RGBA32F 3-D texture.
    const float* texels(int volume) const { return data_[size_t(volume)].data(); }
    glm::vec4 texel(int volume, int x, int y, int z) const;
    // p in texture coordinates: one unit is one period of the volume.
    glm::vec4 sample(int volume, glm::vec3 p) const;

    static float generatorValue(uint32_t seed, int volume, int channel, int x, int y, int z);

private:
    uint32_t seed_;
    std::array<std::array<float, kTexels * 4>, kVolumes> data_;
};

} // namespace strata
