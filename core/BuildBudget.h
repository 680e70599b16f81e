#pragma once
// One memory budget for a terrain build: the density samples, the mesher's scratch, the mesh, its
// occlusion and the copy its consumer makes (the GPU's vertex buffer, a file being written), and on the
// GPU mesher its pools. A project's JSON can be small and its build enormous (noise finer than the
// voxels puts surface in every cell; millions of tiny blocks each carry scratch), so the grid's size
// alone bounds nothing.
//
// A build is checked three times, each before the memory it guards is taken:
//   1. before sampling: the samples and the per-block scratch, which the grid settings fix;
//   2. before sampling too, only when the grid's worst case (every cell crossed) does not fit: the
//      surface's size estimated from the density function at a few thousand random cells;
//   3. while meshing: the blocks' vertices and triangles at the per-vertex and per-triangle costs below,
//      so that an estimate that was low still stops near the budget (the costs are estimates: vector
//      growth and the studio's extra copies can take a build some way past them).
// A refused build says which parameters drive its size; callers keep what they had (the studio its
// last good mesh).

#include "DensityKernel.h"
#include "Project.h"
#include "ScalarField.h"

#include <QString>

#include <optional>

namespace strata {

// The memory this process may have: the machine's physical memory, or its control group's limit when
// lower (a container, a CI job); 0 when unknown.
double physicalMemoryBytes();
// A quarter of the physical memory, or 2 GiB when it is unknown: the rest is the desktop's, the GL
// driver's (llvmpipe keeps every buffer in RAM), the textures' and the other programs'.
double defaultBuildBudgetBytes();
// The budget in force: set by --memory-budget, the studio's Preferences, or STRATA_MEMORY_BUDGET
// (read once), else the default. Process-wide: it is the machine's, not the project's (a file must not
// be able to raise it).
double buildBudgetBytes();
// 0 restores the default.
void setBuildBudgetBytes(double bytes);
// Why STRATA_MEMORY_BUDGET is not a size, when it is set and is not (it is then ignored).
std::optional<QString> memoryBudgetEnvironmentProblem();

// "6GiB", "512 MiB", "2G", "1.5e9": a byte count with an optional binary unit (K, M, G, T; with or
// without "iB"/"B"); nullopt with `error` naming what was wrong.
std::optional<double> parseByteSize(const QString& text, QString& error);
// "5.9 GiB", "512 MiB", "12 KiB".
QString formatBytes(double bytes);

// Per vertex and per triangle of the mesh, from meshing to a delivered mesh: the mesher's block buffers
// (with their growth), the welded mesh, its occlusion and one copy for the consumer.
inline constexpr double kBuildBytesPerVertex = 100.0;
inline constexpr double kBuildBytesPerTriangle = 42.0;
// Bookkeeping of one mesher block beyond its buffers (vector headers, bounds, counters), rounded up.
inline constexpr double kBlockBookkeepingBytes = 640.0;
// At most 5 triangles per cell (the marching-cubes tables) and 3 new vertices (the edges a cell owns).
inline constexpr double kMaxTrianglesPerCell = 5.0;
inline constexpr double kMaxVerticesPerCell = 3.0;

// What a build of this grid takes before its first triangle: the samples, each block's scratch (rows,
// edge caches, bookkeeping) and the occlusion's coarse copy of the field.
double gridFixedBytes(const GridSettings& grid);
// The most a mesh of this grid can take (every cell crossed, 5 triangles each).
double worstCaseMeshBytes(const GridSettings& grid);

struct MeshEstimate {
    double vertices = 0;
    double triangles = 0;
    double bytes() const { return vertices * kBuildBytesPerVertex + triangles * kBuildBytesPerTriangle; }
};
// The mesh's size from the density function at `probes` cells spread at random (a fixed sequence, so
// the same project gives the same figure): each probe's 8 corners give its case, hence its triangles, and
// its lower corner's 3 edges the vertices it owns. ~0.1 s on one core for 64 Ki probes.
MeshEstimate estimateMesh(const DensityKernel& density, const GridGeometry& geometry, int threads = 0,
                          size_t probes = 65536);

// nullopt when a build of the project fits `budget`, otherwise why, with what it would need and the
// parameters that drive it. Runs the estimate only when the worst case does not fit.
std::optional<QString> checkBuildBudget(const Project& project, const DensityKernel& density, double budget,
                                        int threads = 0);
// The message for a mesh that passed the budget while it was being made.
QString meshOverBudgetMessage(const Project& project, double budget, size_t triangles, double fraction);

} // namespace strata
