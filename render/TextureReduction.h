#pragma once
// Reducing an image by a whole factor with a box filter, a band of rows at a time: each output pixel is the
// mean of the factor x factor source pixels it covers (fewer at the right and bottom edges when the size does
// not divide). Streaming is the point: an image too large to keep is reduced while it is decoded, so only
// the reduced image and one band of source rows are ever in memory. A box filter, not a wider kernel,
// because the GPU then builds the mipmaps with one too (glGenerateMipmap), so what the terrain samples at a
// distance is what a full-size texture would have given.

#include <vector>

namespace strata::render {

class BoxReduction {
public:
    // `out` holds reducedSide(width, factor) x reducedSide(height, factor) pixels of `channels` floats.
    BoxReduction(int width, int height, int channels, int factor, float* out);
    static int reducedSide(int side, int factor) { return (side + factor - 1) / factor; }

    // The next `count` source rows, top-down, `channels` interleaved floats each. Returns how many output
    // rows are complete so far (they do not change again).
    int addRows(const float* rows, int count);

private:
    int width_, height_, channels_, factor_, outWidth_;
    float* out_;
    std::vector<double> sum_; // the output row being accumulated
    int sourceRow_ = 0;       // the next source row
    int rowsInSum_ = 0;
    int outRow_ = 0;
};

} // namespace strata::render
