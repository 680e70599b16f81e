// GPU marching cubes and the terrain frame, headless through EGL (llvmpipe here; the same binary runs
// unchanged on a hardware driver). Each iteration ends with the GPU idle (finish() reads the counters
// back; frames end with glFinish), so wall time is GPU time plus submission.

#include "BenchGl.h"
#include "GpuTerrainMesher.h"
#include "OffscreenRender.h"
#include "ProjectFile.h"
#include "TerrainBuilder.h"
#include "TerrainRenderer.h"

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <memory>

namespace strata {
namespace {

using bench::context;

Project defaultProject()
{
    const ProjectLoad r =
        loadProject(QStringLiteral(STRATA_SOURCE_DIR "/resources/projects/cascades.strata.json"));
    return *r.project;
}

// A GPU mesher with the project's mesh made (pools sized), on the benchmarks' context.
bool readyMesher(render::GpuTerrainMesher& gpu, const Project& p, benchmark::State& state)
{
    context();
    if (!gpu.initialize()) {
        state.SkipWithError(gpu.error().c_str());
        return false;
    }
    gpu.request(p);
    gpu.finish();
    return true;
}

// Every block of the default cascades volume (3 x 8 x 3 blocks of 48^3): density, edges, vertices with
// AO, triangles. Each iteration changes the seed, as an edit of the density would.
void GpuFullRebuild(benchmark::State& state)
{
    Project p = defaultProject();
    render::GpuTerrainMesher gpu;
    if (!readyMesher(gpu, p, state)) return;
    // The steady state of an artist trying seeds: the pools have grown to fit (a first build of each
    // allocates fresh pages, ~10 us per 4 KiB on first touch on the 2-core VM).
    for (int seed : {2, 3}) {
        p.density.seed = seed;
        gpu.request(p);
        gpu.finish();
    }
    for (auto _ : state) {
        p.density.seed = p.density.seed % 1000 + 1;
        gpu.request(p);
        gpu.finish();
    }
    state.counters["triangles"] = double(gpu.stats().triangles);
    gpu.release();
}
BENCHMARK(GpuFullRebuild)->Unit(benchmark::kMillisecond)->UseRealTime();

// The denominator of "a GPU full rebuild no slower than the CPU mesher on all cores", in the same binary
// so that both see the same machine (run with --benchmark_enable_random_interleaving=true): the studio's
// CPU path on the same project and seeds, density, marching cubes and occlusion on every core.
void CpuFullRebuild(benchmark::State& state)
{
    Project p = defaultProject();
    TerrainBuilder builder;
    Mesh mesh;
    for (int seed : {2, 3}) {
        p.density.seed = seed;
        builder.build(p, mesh);
    }
    for (auto _ : state) {
        p.density.seed = p.density.seed % 1000 + 1;
        builder.build(p, mesh);
        benchmark::DoNotOptimize(mesh.ao.data());
    }
    state.counters["triangles"] = double(mesh.triangleCount());
}
BENCHMARK(CpuFullRebuild)->Unit(benchmark::kMillisecond)->UseRealTime();

// One block of the default volume (its samples kept): what a local edit costs.
void GpuOneBlockRebuild(benchmark::State& state)
{
    const Project p = defaultProject();
    render::GpuTerrainMesher gpu;
    if (!readyMesher(gpu, p, state)) return;
    // A block on the surface: the middle of the volume.
    const int block = (p.grid.blocksY / 2 * p.grid.blocksX) + p.grid.blocksX / 2 +
                      p.grid.blocksX * p.grid.blocksY * (p.grid.blocksZ / 2);
    for (auto _ : state) {
        gpu.rebuildBlock(block);
        gpu.finish();
    }
    gpu.release();
}
BENCHMARK(GpuOneBlockRebuild)->Unit(benchmark::kMillisecond)->UseRealTime();

// A frame of the default view (scene, 4x MSAA resolve, OCIO display pass) at the argument's size.
void TerrainFrame(benchmark::State& state)
{
    const Project p = defaultProject();
    render::GpuTerrainMesher gpu;
    if (!readyMesher(gpu, p, state)) return;
    render::TerrainRenderer renderer;
    renderer.initialize();
    renderer.setGpuMesher(&gpu);
    renderer.setColourConfig(render::ColourConfig::bundled());
    const int w = int(state.range(0)), h = int(state.range(1));
    bench::timeFrames(state, renderer, render::terrainFrame(p, w, h), p.colour);
    renderer.release();
    gpu.release();
}
BENCHMARK(TerrainFrame)->Args({1280, 720})->Args({1920, 1080})->Unit(benchmark::kMillisecond)->UseRealTime();

} // namespace
} // namespace strata
