#include "TextureReduction.h"

#include <algorithm>

namespace strata::render {

BoxReduction::BoxReduction(int width, int height, int channels, int factor, float* out)
    : width_(width)
    , height_(height)
    , channels_(channels)
    , factor_(std::max(1, factor))
    , outWidth_(reducedSide(width, std::max(1, factor)))
    , out_(out)
    , sum_(size_t(outWidth_) * size_t(channels))
{
}

int BoxReduction::addRows(const float* rows, int count)
{
    const size_t rowFloats = size_t(width_) * size_t(channels_);
    for (int r = 0; r < count && sourceRow_ < height_; ++r, ++sourceRow_) {
        const float* p = rows + size_t(r) * rowFloats;
        for (int ox = 0; ox < outWidth_; ++ox) {
            double* s = &sum_[size_t(ox) * size_t(channels_)];
            const int columns = std::min(factor_, width_ - ox * factor_);
            for (int x = 0; x < columns; ++x, p += channels_)
                for (int c = 0; c < channels_; ++c) s[c] += double(p[c]);
        }
        ++rowsInSum_;
        if (rowsInSum_ < factor_ && sourceRow_ + 1 < height_) continue;
        // The output row is complete: the mean of what each box held.
        float* o = out_ + size_t(outRow_) * size_t(outWidth_) * size_t(channels_);
        for (int ox = 0; ox < outWidth_; ++ox) {
            const int columns = std::min(factor_, width_ - ox * factor_);
            const double n = double(columns) * double(rowsInSum_);
            for (int c = 0; c < channels_; ++c) {
                const size_t i = size_t(ox) * size_t(channels_) + size_t(c);
                o[i] = float(sum_[i] / n);
            }
        }
        std::fill(sum_.begin(), sum_.end(), 0.0);
        rowsInSum_ = 0;
        ++outRow_;
    }
    return outRow_;
}

} // namespace strata::render
