#include "ProgressiveBuild.h"

namespace strata {
namespace {
double samples(const GridSettings& g, int voxelsPerBlock)
{
    auto axis = [voxelsPerBlock](int blocks) { return double(blocks) * voxelsPerBlock + 1.0; };
    return axis(g.blocksX) * axis(g.blocksY) * axis(g.blocksZ);
}
} // namespace

int coarseStride(const GridSettings& grid)
{
    int stride = 1;
    while (stride < 4 && samples(grid, grid.voxelsPerBlock / stride) > kCoarseStageMaxSamples &&
           grid.voxelsPerBlock / (stride * 2) >= 4)
        stride *= 2;
    return stride;
}

Project coarseProject(const Project& project, int stride)
{
    Project p = project;
    if (stride <= 1) return p;
    p.grid.voxelsPerBlock = project.grid.voxelsPerBlock / stride;
    p.ao.shortRange = project.ao.shortRange / float(stride);
    return p;
}

} // namespace strata
