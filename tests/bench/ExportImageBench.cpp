// make bench, strata_export_bench: a project loaded, meshed and rendered, as `strata render` does it in
// one process (issue 15's target: "a project with 1,000 strokes loads, meshes and renders no slower than
// 1.2x the same project without them"). Each iteration reads the project from its JSON bytes and exports
// its terrain view at 1280x720 through render::exportImage: a GL context of its own, the textures, the CPU
// mesh with its occlusion, the renderer's set-up, the upload and the frame; only the PNG is not written
// (the written file is `strata render`'s; docs/benchmarks.md times it apart). A binary of its own:
// exportImage's context ends the EGL display, which strata_gpu_bench's shared context lives on.

#include "ExportRender.h"
#include "ProjectFile.h"
#include "SculptedProject.h"

#include <benchmark/benchmark.h>

#include <cstdlib>

namespace strata::bench {
namespace {

// 0: the default project; 1: the same with 1,000 strokes; 2: the same, read once before the loop, so
// that what is left is the strokes' extra surface meshed and drawn (no layer format can take it away).
void BM_ProjectToImage(benchmark::State& state)
{
    const bool strokes = state.range(0) != 0, readBefore = state.range(0) == 2;
    const QByteArray& bytes = defaultProjectBytes(strokes);
    const ProjectLoad before = parseProject(bytes, QString());
    if (!before.ok()) {
        state.SkipWithError("the project does not load");
        return;
    }
    size_t triangles = 0;
    const auto exportOnce = [&]() -> bool {
        const ProjectLoad load = readBefore ? ProjectLoad{} : parseProject(bytes, QString());
        if (!readBefore && !load.ok()) {
            state.SkipWithError("the project does not load");
            return false;
        }
        render::ExportRequest request;
        request.project = readBefore ? *before.project : *load.project;
        request.mesher = "cpu"; // the studio's and the CLI's choice on llvmpipe, and a GPU's fair peer elsewhere
        const render::ExportResult result = render::exportImage(request);
        if (!result.ok()) {
            state.SkipWithError(result.error.c_str());
            return false;
        }
        triangles = result.triangles;
        benchmark::DoNotOptimize(result.image.display.data());
        return true;
    };
    // The first exports of a process are slower (~1.15 s, then ~0.85 s, then ~0.7 s for the sculpted
    // project here): the heap growing to fit, the driver's first programs. Two untimed ones first, so that
    // every repetition measures the steady state (a fresh process's cost is `strata render`'s, timed apart).
    for (int warm = 0; warm < 2; ++warm)
        if (!exportOnce()) return;
    for (auto _ : state)
        if (!exportOnce()) return;
    state.SetLabel(!strokes ? "no strokes" : readBefore ? "1000 strokes, read before" : "1000 strokes");
    state.counters["file MiB"] = double(bytes.size()) / (1024.0 * 1024.0);
    state.counters["triangles"] = double(triangles);
}
BENCHMARK(BM_ProjectToImage)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

} // namespace
} // namespace strata::bench
