#include "AmbientOcclusionField.h"

#include "AmbientOcclusion.h"

#include <glm/common.hpp>

#include <algorithm>
#include <cstring>

namespace strata {

ScalarField subsampleField(const ScalarField& f, int stride)
{
    ScalarField c;
    subsampleFieldInto(f, stride, c);
    return c;
}

void subsampleFieldInto(const ScalarField& f, int stride, ScalarField& c)
{
    GridGeometry g = f.geometry;
    g.points = (g.points - 1) / stride + 1;
    g.spacing *= float(stride);
    c.resize(g);
    for (int k = 0; k < g.points.z; ++k)
        for (int j = 0; j < g.points.y; ++j)
            for (int i = 0; i < g.points.x; ++i)
                c.values[c.index(i, j, k)] = f.at(i * stride, j * stride, k * stride);
}

namespace {
using F4 = float __attribute__((vector_size(16)));
using I4 = int __attribute__((vector_size(16)));

// Bit i of the result: whether row[i] > 0, for n samples, into ceil(n / 64) words; four samples a vector
// (the field is 32 MB on the default project: the mask is as fast as it reads).
void positiveBits(const float* row, int n, uint64_t* out)
{
    for (int w = 0; w * 64 < n; ++w) {
        const int end = std::min(64, n - w * 64);
        const float* at = row + w * 64;
        uint64_t bits = 0;
        int i = 0;
        for (; i + 4 <= end; i += 4) {
            F4 v;
            std::memcpy(&v, at + i, sizeof v);
            const I4 m = v > 0.0f;
            bits |= uint64_t((m[0] & 1) | (m[1] & 2) | (m[2] & 4) | (m[3] & 8)) << i;
        }
        for (; i < end; ++i) bits |= uint64_t(at[i] > 0.0f) << i;
        out[w] = bits;
    }
}
} // namespace

void buildCellMask(const ScalarField& f, AoCellMask& m, int threads)
{
    const glm::ivec3 points = f.geometry.points;
    m.cells = glm::max(points - 1, 1);
    const int rowWords = (m.cells.x + 63) / 64;
    m.rowBits = rowWords * 64;
    m.words.assign(size_t(rowWords) * size_t(m.cells.y) * size_t(m.cells.z), 0);
    if (f.values.empty()) return;
    // A cell may block where one of its corners is > 0: OR the sign bits of the four rows of samples
    // at its corners, then each bit with the next one (the cell's far x corner). Rows of samples have
    // one word more than rows of cells when points.x is a multiple of 64 plus one.
    const int pointWords = (points.x + 63) / 64;
    const uint64_t lastCellBits = m.cells.x % 64 ? (uint64_t(1) << (m.cells.x % 64)) - 1u : ~uint64_t(0);
    parallelFor(size_t(m.cells.z), threads, [&](size_t layer) {
        const int k = int(layer), k1 = std::min(k + 1, points.z - 1);
        std::vector<uint64_t> lower(size_t(pointWords) * 2 + 1, 0), upper(size_t(pointWords) * 2 + 1, 0);
        std::vector<uint64_t> any(size_t(pointWords) + 1, 0);
        positiveBits(f.values.data() + f.index(0, 0, k), points.x, lower.data());
        positiveBits(f.values.data() + f.index(0, 0, k1), points.x, upper.data());
        for (int j = 0; j < m.cells.y; ++j) {
            // An axis of one point has no far corner: its one cell reads its one sample (as sampleField).
            const int j1 = std::min(j + 1, points.y - 1);
            uint64_t* lowerNext = lower.data() + pointWords;
            uint64_t* upperNext = upper.data() + pointWords;
            positiveBits(f.values.data() + f.index(0, j1, k), points.x, lowerNext);
            positiveBits(f.values.data() + f.index(0, j1, k1), points.x, upperNext);
            for (int w = 0; w < pointWords; ++w) any[size_t(w)] = lower[w] | upper[w] | lowerNext[w] | upperNext[w];
            uint64_t* words = m.words.data() + m.bitIndex(0, j, k) / 64;
            const bool onePoint = points.x == 1; // its one cell reads sample 0 only
            for (int w = 0; w < rowWords; ++w) {
                const uint64_t next = onePoint ? 0 : (any[size_t(w)] >> 1) | (any[size_t(w) + 1] << 63);
                words[w] = any[size_t(w)] | next;
            }
            words[rowWords - 1] &= lastCellBits;
            std::copy(lowerNext, lowerNext + pointWords, lower.data());
            std::copy(upperNext, upperNext + pointWords, upper.data());
        }
    });
}

void prepareAoWorkspace(const ScalarField& field, AoWorkspace& w, int threads)
{
    subsampleFieldInto(field, AoRayPlan::kLongRangeStride, w.coarse);
    buildCellMask(field, w.fineMask, threads);
    buildCellMask(w.coarse, w.coarseMask, 1); // 64 times smaller
}

} // namespace strata
