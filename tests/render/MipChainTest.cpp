// The CPU mip chain of render/MipChain.h: box averages, OpenGL's row order and its floor() sizes.

#include "MipChain.h"

#include <gtest/gtest.h>

namespace strata::render {
namespace {

TEST(MipChain, AveragesEachTwoByTwoBoxInOpenGLsRowOrder)
{
    // 4 x 2, one channel, rows top-down as decoded: the top row 0..3, the bottom row 10..13.
    const float image[] = {0, 1, 2, 3, 10, 11, 12, 13};
    int w = 0, h = 0;
    const auto level = halveLevel(image, 4, 2, 1, true, w, h);
    ASSERT_EQ(w, 2);
    ASSERT_EQ(h, 1);
    EXPECT_FLOAT_EQ(level[0], (0 + 1 + 10 + 11) / 4.0f);
    EXPECT_FLOAT_EQ(level[1], (2 + 3 + 12 + 13) / 4.0f);
}

TEST(MipChain, FlipsRowsOnlyWhenAsked)
{
    // 2 x 4: rows (in memory) 0, 1, 2, 3, each two equal pixels.
    const float image[] = {0, 0, 1, 1, 2, 2, 3, 3};
    int w = 0, h = 0;
    const auto bottomUp = halveLevel(image, 2, 4, 1, false, w, h);
    ASSERT_EQ(h, 2);
    EXPECT_FLOAT_EQ(bottomUp[0], 0.5f); // memory rows 0 and 1 stay first
    EXPECT_FLOAT_EQ(bottomUp[1], 2.5f);
    const auto flipped = halveLevel(image, 2, 4, 1, true, w, h);
    EXPECT_FLOAT_EQ(flipped[0], 2.5f); // the image's bottom rows come first
    EXPECT_FLOAT_EQ(flipped[1], 0.5f);
}

TEST(MipChain, OddAndThinSizesHalveWithFloor)
{
    std::vector<float> image(5 * 3 * 3, 1.0f); // 5 x 3, RGB
    int w = 0, h = 0;
    auto level = halveLevel(image.data(), 5, 3, 3, true, w, h);
    EXPECT_EQ(w, 2);
    EXPECT_EQ(h, 1);
    for (float v : level) EXPECT_FLOAT_EQ(v, 1.0f);
    const float column[] = {1, 3}; // 1 x 2
    level = halveLevel(column, 1, 2, 1, false, w, h);
    ASSERT_EQ(w, 1);
    ASSERT_EQ(h, 1);
    EXPECT_FLOAT_EQ(level[0], 2.0f) << "a one-pixel side averages with itself";
}

} // namespace
} // namespace strata::render
