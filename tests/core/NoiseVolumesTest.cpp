#include "NoiseVolumes.h"

#include <gtest/gtest.h>

namespace strata {
namespace {

TEST(NoiseVolumes, SameSeedSameVolumesOtherSeedOthers)
{
    const NoiseVolumes a(7), b(7), c(8);
    int differ = 0;
    for (int v = 0; v < NoiseVolumes::kVolumes; ++v)
        for (int i = 0; i < 16; ++i) {
            EXPECT_EQ(a.texel(v, i, 3, 5), b.texel(v, i, 3, 5));
            differ += a.texel(v, i, 3, 5) != c.texel(v, i, 3, 5);
        }
    EXPECT_GT(differ, 60);
}

TEST(NoiseVolumes, ValuesCoverMinusOneToOne)
{
    const NoiseVolumes n(1);
    double sum = 0, lo = 1, hi = -1;
    for (int i = 0; i < NoiseVolumes::kTexels * 4; ++i) {
        const float v = n.texels(0)[i];
        sum += v;
        lo = std::min(lo, double(v));
        hi = std::max(hi, double(v));
    }
    EXPECT_GE(lo, -1.0);
    EXPECT_LT(hi, 1.0);
    EXPECT_LT(lo, -0.99);
    EXPECT_GT(hi, 0.99);
    EXPECT_NEAR(sum / (NoiseVolumes::kTexels * 4), 0.0, 0.02) << "uniform in [-1, 1): mean near 0";
}

TEST(NoiseVolumes, TexelCentresReproduceTexelsAndSamplingWraps)
{
    const NoiseVolumes n(3);
    const glm::vec3 centre = (glm::vec3(4, 9, 15) + 0.5f) / 16.0f;
    EXPECT_EQ(n.sample(1, centre), n.texel(1, 4, 9, 15));
    const glm::vec3 p(0.123f, -0.71f, 2.4f);
    for (int v = 0; v < 4; ++v) {
        const glm::vec4 a = n.sample(v, p), b = n.sample(v, p + glm::vec3(1, -2, 3));
        for (int c = 0; c < 4; ++c) EXPECT_NEAR(a[c], b[c], 1e-5f) << "tileable: period 1";
    }
    // Halfway between two texel centres along x: their mean (GL_LINEAR).
    const glm::vec3 mid = (glm::vec3(15.0f + 0.5f + 0.5f, 2.5f, 2.5f)) / 16.0f;
    const glm::vec4 expected = (n.texel(0, 15, 2, 2) + n.texel(0, 0, 2, 2)) * 0.5f;
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(n.sample(0, mid)[c], expected[c], 1e-6f) << "wraps from 15 to 0";
}

TEST(NoiseVolumes, GeneratorIsTheDocumentedOne)
{
    // Pinned so that a change of generator, which would change every project's terrain, is deliberate.
    // The values come from an independent Python implementation of the formula in NoiseVolumes.h.
    EXPECT_FLOAT_EQ(NoiseVolumes::generatorValue(1, 0, 0, 0, 0, 0), NoiseVolumes(1).texel(0, 0, 0, 0).x);
    EXPECT_NEAR(NoiseVolumes::generatorValue(1, 0, 0, 0, 0, 0), 0.5326035f, 1e-6f);
    EXPECT_NEAR(NoiseVolumes::generatorValue(42, 3, 2, 15, 7, 1), -0.4390113f, 1e-6f);
}

} // namespace
} // namespace strata
