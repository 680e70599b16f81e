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

void BM_ProjectToImage(benchmark::State& state)
{
    const bool strokes = state.range(0) != 0;
    const QByteArray& bytes = defaultProjectBytes(strokes);
    size_t triangles = 0;
    for (auto _ : state) {
        const ProjectLoad load = parseProject(bytes, QString());
        if (!load.ok()) {
            state.SkipWithError("the project does not load");
            return;
        }
        render::ExportRequest request;
        request.project = *load.project;
        request.mesher = "cpu"; // the studio's and the CLI's choice on llvmpipe, and a GPU's fair peer elsewhere
        const render::ExportResult result = render::exportImage(request);
        if (!result.ok()) {
            state.SkipWithError(result.error.c_str());
            return;
        }
        triangles = result.triangles;
        benchmark::DoNotOptimize(result.image.display.data());
    }
    state.SetLabel(strokes ? "1000 strokes" : "no strokes");
    state.counters["file MiB"] = double(bytes.size()) / (1024.0 * 1024.0);
    state.counters["triangles"] = double(triangles);
}
BENCHMARK(BM_ProjectToImage)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

} // namespace
} // namespace strata::bench
