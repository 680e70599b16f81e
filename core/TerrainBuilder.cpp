#include "TerrainBuilder.h"

#include "AmbientOcclusion.h"
#include "DensityEvaluation.h"

#include <chrono>

namespace strata {
namespace {
double msSince(std::chrono::steady_clock::time_point t0)
{
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}
} // namespace

TerrainBuildStats TerrainBuilder::build(const Project& project, Mesh& out, int threads)
{
    TerrainBuildStats stats;
    const DensityKernel density(project.density);
    const GridGeometry geometry = GridGeometry::fromSettings(project.grid);

    auto t0 = std::chrono::steady_clock::now();
    evaluateDensity(density, geometry, field_, threads);
    stats.densityMs = msSince(t0);

    t0 = std::chrono::steady_clock::now();
    const MeshStats ms = mesher_.meshInto(field_, {threads, project.grid.voxelsPerBlock}, out);
    stats.meshMs = msSince(t0);

    t0 = std::chrono::steady_clock::now();
    computeAmbientOcclusion(field_, density, project.ao, out, threads);
    stats.aoMs = msSince(t0);

    stats.voxels = size_t(geometry.cells().x) * size_t(geometry.cells().y) * size_t(geometry.cells().z);
    stats.blocks = ms.blocks;
    return stats;
}

} // namespace strata
