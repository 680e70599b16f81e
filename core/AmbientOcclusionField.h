#pragma once
// What occlusion rays read besides the field itself: its 4x-subsampled copy for long-range samples, and
// per field a mask of the cells that can block a ray.
//
// A ray is blocked where the trilinear sample is > 0. In a cell whose eight corners are all <= 0 (or NaN)
// no sample is: each mix() of non-positive values with weights in [0, 1] stays <= 0. Such an "air" cell
// needs no interpolation and, above all, no read of the field, which is 32 MB on the default project and
// far out of cache, where the mask is 1.3 MB: on the default project 3 in 4 samples of a ray fall in air
// cells (docs/benchmarks.md). The test is exact: a ray gives the same answer with or without the mask.

#include "ParallelFor.h"
#include "ScalarField.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace strata {

// Every stride-th sample per axis, from the first: (points - 1) / stride + 1 samples an axis. The Into
// variant keeps out's buffer when it is large enough.
ScalarField subsampleField(const ScalarField& field, int stride);
void subsampleFieldInto(const ScalarField& field, int stride, ScalarField& out);

// One bit per cell, set where a corner is > 0 (the cell may block a ray), x fastest, each row of cells
// padded to whole 64-bit words so that rows can be filled in parallel. Cells are indexed as sampleField
// picks them: (i, j, k) is the cell from sample (i, j, k); an axis of one point has one cell.
struct AoCellMask {
    glm::ivec3 cells{0}; // per axis, max(points - 1, 1)
    int rowBits = 0;     // cells.x rounded up to whole words
    std::vector<uint64_t> words;

    size_t bitIndex(int i, int j, int k) const
    {
        return (size_t(k) * size_t(cells.y) + size_t(j)) * size_t(rowBits) + size_t(i);
    }
    bool mayBlock(int i, int j, int k) const
    {
        const size_t b = bitIndex(i, j, k);
        return (words[b / 64] >> (b % 64)) & 1u;
    }
};

// Fills `mask` for `field` (its buffer kept when large enough), over z layers on `threads` threads.
void buildCellMask(const ScalarField& field, AoCellMask& mask, int threads = 0);

// What one occlusion run reads besides the field: its long-range copy and both cell masks. A caller that
// runs often (TerrainBuilder) keeps one, so a run writes into warm pages (a first touch of a page costs
// ~10 us on the 2-core VM; these are ~1.9 MB on the default project).
struct AoWorkspace {
    ScalarField coarse;
    AoCellMask fineMask;
    AoCellMask coarseMask;
};

// Fills `w` for `field`: the copy every AoRayPlan::kLongRangeStride-th sample, and the masks.
void prepareAoWorkspace(const ScalarField& field, AoWorkspace& w, int threads = 0);

} // namespace strata
