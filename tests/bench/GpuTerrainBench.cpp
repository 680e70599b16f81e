// GPU marching cubes and the terrain frame, headless through EGL (llvmpipe here; the same binary runs
// unchanged on a hardware driver). Each iteration ends with the GPU idle (finish() reads the counters
// back; frames end with glFinish), so wall time is GPU time plus submission.

#include "BenchGl.h"
#include "ColourConfig.h"
#include "FrameBudget.h"
#include "GpuTerrainMesher.h"
#include "OffscreenRender.h"
#include "ProgressiveBuild.h"
#include "ProjectFile.h"
#include "RestFrame.h"
#include "TerrainBuilder.h"
#include "TerrainRenderer.h"
#include "TriplanarImages.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <memory>
#include <thread>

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
    if (const render::Status started = gpu.initialize(); !started) {
        state.SkipWithError(started.message().c_str());
        return false;
    }
    if (const render::Result<int> requested = gpu.request(p); !requested) {
        state.SkipWithError(requested.message().c_str());
        return false;
    }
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
        static_cast<void>(gpu.request(p)); // the project readyMesher() requested, another seed: it fits
        gpu.finish();
    }
    for (auto _ : state) {
        p.density.seed = p.density.seed % 1000 + 1;
        static_cast<void>(gpu.request(p));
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

// The default view as the studio draws it on llvmpipe: the CPU mesher's mesh with its occlusion, and the
// progressive rebuild's coarse mesh for frames the budget reduces to it; the project's textures, the
// bundled OCIO config.
struct DefaultView {
    Project project = defaultProject();
    render::TerrainRenderer renderer;
    render::TextureCache cache{render::ColourConfig::bundled()};

    bool ready(benchmark::State& state)
    {
        context();
        TerrainBuilder builder;
        Mesh full, coarse;
        builder.build(project, full);
        builder.build(coarseProject(project, coarseStride(project.grid)), coarse);
        QStringList warnings;
        const render::TriplanarImages images = render::loadTriplanarImages(project, cache, warnings);
        if (!renderer.initialize() || !warnings.isEmpty()) {
            state.SkipWithError("terrain renderer or textures unavailable");
            return false;
        }
        renderer.upload(full);
        renderer.uploadCoarse(coarse);
        renderer.setTextures(images);
        renderer.setColourConfig(render::ColourConfig::bundled());
        return true;
    }
    ~DefaultView() { renderer.release(); }
};

// The resting frame of the default view (scene, antialiasing, OCIO display pass) at the arguments' size,
// antialiased as the third argument says (render::Antialiasing: 1 4x MSAA, 2 the edge filter, 3 none; Auto
// is the filter on llvmpipe).
void TerrainFrame(benchmark::State& state)
{
    DefaultView v;
    if (!v.ready(state)) return;
    const int w = int(state.range(0)), h = int(state.range(1));
    render::PreviewFrame f = render::terrainFrame(v.project, w, h);
    f.quality.antialiasing = render::Antialiasing(state.range(2));
    state.SetLabel(std::string(render::antialiasingName(f.quality.antialiasing)));
    bench::timeFrames(state, v.renderer, f, v.project.colour);
}
BENCHMARK(TerrainFrame)
    ->ArgsProduct({{1280}, {720}, {int(render::Antialiasing::Multisample), int(render::Antialiasing::EdgeFilter),
                                   int(render::Antialiasing::None)}})
    ->Args({1920, 1080, int(render::Antialiasing::EdgeFilter)})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The same frame as the viewport draws it at rest where full frames do not fit the budget (render/RestFrame.h):
// in steps, each issued once the last one's fence has signalled, polled every millisecond as the viewport's
// timer does. The third argument: 0 the sun's shadow map kept (the frame at rest after an orbit), 1 drawn
// again (after a change of the sun; TerrainFrame's first frame draws it too). Counters: the steps, and the
// longest time one step held the calling thread (its issue).
void RestFrameInSteps(benchmark::State& state)
{
    DefaultView v;
    if (!v.ready(state)) return;
    render::PreviewFrame f = render::terrainFrame(v.project, int(state.range(0)), int(state.range(1)));
    render::RestFrame rest;
    const auto draw = [&] {
        rest.start(v.renderer, f, v.project.colour);
        while (!rest.advance()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    };
    draw(); // the map and the view transform's shaders made once, as the viewport's first frames do
    double longest = 0.0;
    int steps = 0;
    for (auto _ : state) {
        if (state.range(2)) f.light.azimuth += 1.0f;
        draw();
        longest = std::max(longest, rest.longestIssueMs());
        steps = rest.steps();
    }
    state.counters["steps"] = double(steps);
    state.counters["longestStepMs"] = longest;
    rest.release();
}
BENCHMARK(RestFrameInSteps)->Args({1280, 720, 0})->Args({1280, 720, 1})->Unit(benchmark::kMillisecond)->UseRealTime();

// TerrainFrame as it was measured before the frame budget (issue 12's 1356 ms): the GPU mesher's mesh and
// no textures (grey stand-ins), so that the resting frame can be compared with the figures of then.
void TerrainFrameUntextured(benchmark::State& state)
{
    const Project p = defaultProject();
    render::GpuTerrainMesher gpu;
    if (!readyMesher(gpu, p, state)) return;
    render::TerrainRenderer renderer;
    if (!renderer.initialize()) {
        state.SkipWithError("terrain renderer unavailable");
        return;
    }
    renderer.setGpuMesher(&gpu);
    renderer.setColourConfig(render::ColourConfig::bundled());
    bench::timeFrames(state, renderer, render::terrainFrame(p, 1280, 720), p.colour);
    renderer.release();
    gpu.release();
}
BENCHMARK(TerrainFrameUntextured)->Unit(benchmark::kMillisecond)->UseRealTime();

// Frames as the viewport draws them under its frame budget (default budget, Auto) at a display size, each
// frame's cost fed back as the viewport does.
struct BudgetedFrames {
    DefaultView& v;
    glm::ivec2 display;
    bench::DisplayTarget target{display.x, display.y, GL_RGBA8};
    render::FrameBudget budget;
    render::PreviewFrame f = render::terrainFrame(v.project, display.x, display.y);

    void draw(bool moving)
    {
        const render::FrameQuality q = budget.next(moving);
        const glm::ivec2 scene = render::sceneSize(display, q.scale);
        f.width = scene.x;
        f.height = scene.y;
        f.quality = q;
        const auto start = std::chrono::steady_clock::now();
        v.renderer.renderScene(f);
        v.renderer.present(target.framebuffer, v.project.colour, display);
        glFinish();
        budget.record(q, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }
    // The resting frame the studio draws first, then moving frames until the budget has converged.
    void converge()
    {
        draw(false);
        for (int i = 0; i < 8; ++i) draw(true);
    }
};

// The studio's moving-camera frame at the argument's display size, the camera orbiting a degree a frame;
// the budget converges before the timing.
void NavigationFrame(benchmark::State& state)
{
    DefaultView v;
    if (!v.ready(state)) return;
    BudgetedFrames frames{v, {int(state.range(0)), int(state.range(1))}};
    frames.converge();
    for (auto _ : state) {
        frames.f.camera.yaw += 1.0f;
        frames.draw(true);
    }
    state.counters["scale"] = double(frames.f.quality.scale);
    state.counters["coarse"] = frames.f.quality.coarseMesh ? 1.0 : 0.0;
    state.counters["fullFrameMs"] = frames.budget.fullFrameMs();
}
BENCHMARK(NavigationFrame)->Args({1280, 720})->Args({1920, 1080})->Unit(benchmark::kMillisecond)->UseRealTime();

// A density edit (a seed change) on the default project to the viewport, on llvmpipe's path: the stages the
// studio's TerrainRebuilder runs in order on its thread (the coarse mesh with its occlusion, then the full
// mesh, then its occlusion; each builder keeps its buffers between edits, as the thread does), each stage
// uploaded and drawn as the viewport draws it while something changes (the frame budget's quality, the
// budget converged beforehand). EditToPreview ends with the coarse stage's frame, EditToFull with the frame
// of the full mesh with its occlusion. The full-quality frame at rest follows 200 ms later (TerrainFrame).
struct EditToViewport {
    DefaultView v;
    TerrainBuilder coarseBuilder, fullBuilder;
    Mesh coarse, full;
    std::unique_ptr<BudgetedFrames> frames;

    bool ready(benchmark::State& state)
    {
        if (!v.ready(state)) return false;
        frames.reset(new BudgetedFrames{v, {1280, 720}});
        frames->converge();
        return true;
    }
    void coarseStage()
    {
        const Project c = coarseProject(v.project, coarseStride(v.project.grid));
        TerrainBuildStats stats;
        coarseBuilder.buildMesh(c, coarse, stats);
        coarseBuilder.buildOcclusion(c, coarse, stats);
        v.renderer.upload(coarse); // drawn until the full mesh is whole
        v.renderer.uploadCoarse(coarse);
        frames->draw(true);
    }
    void fullStages()
    {
        TerrainBuildStats stats;
        fullBuilder.buildMesh(v.project, full, stats);
        v.renderer.upload(full);
        frames->draw(true);
        fullBuilder.buildOcclusion(v.project, full, stats);
        v.renderer.upload(full);
        frames->draw(true);
    }
};

void EditToPreview(benchmark::State& state)
{
    EditToViewport e;
    if (!e.ready(state)) return;
    for (auto _ : state) {
        e.v.project.density.seed = e.v.project.density.seed % 1000 + 1;
        e.coarseStage();
    }
    state.counters["triangles"] = double(e.coarse.triangleCount());
}
BENCHMARK(EditToPreview)->Unit(benchmark::kMillisecond)->UseRealTime();

void EditToFull(benchmark::State& state)
{
    EditToViewport e;
    if (!e.ready(state)) return;
    for (auto _ : state) {
        e.v.project.density.seed = e.v.project.density.seed % 1000 + 1;
        e.coarseStage();
        e.fullStages();
    }
    state.counters["triangles"] = double(e.full.triangleCount());
}
BENCHMARK(EditToFull)->Unit(benchmark::kMillisecond)->UseRealTime();

} // namespace
} // namespace strata
