// make bench: sculpting (issue 15). One dab of a radius-0.3 brush on the default project, the dab to the
// updated CPU mesh (an update of the blocks it touched, against the whole terrain), and the default project
// with 1,000 strokes against the same project without them: read from its JSON, meshed with occlusion.

#include "DensityEvaluation.h"
#include "DensityKernel.h"
#include "DensitySimdKernel.h"
#include "ProjectFile.h"
#include "SculptBrush.h"
#include "SculptLayerJson.h"
#include "SculptedProject.h"
#include "TerrainBuilder.h"

#include <QFile>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace strata::bench {
namespace {

// The default project's procedural density on a grid box, as the studio's brush reads it.
struct Procedural {
    DensityKernel kernel;
    DensitySimdKernel simd;
    explicit Procedural(const Project& p) : kernel(p.density), simd(kernel) {}
    DensityOnGrid onGrid() const
    {
        return [this](const GridGeometry& g, ScalarField& out) { evaluateDensity(simd, g, out); };
    }
};

// A point on the default rock's surface, at mid-height on its first pillar's side.
glm::vec3 surfacePoint(const Project& p, const DensityKernel& k)
{
    const Pillar& pillar = p.density.pillars.at(0);
    glm::vec3 a(pillar.x, 0.0f, pillar.z), b(pillar.x + 1.5f, 0.0f, pillar.z);
    for (int i = 0; i < 40; ++i) {
        const glm::vec3 m = 0.5f * (a + b);
        (k(m) > 0.0f ? a : b) = m;
    }
    return a;
}

void BM_SculptDab(benchmark::State& state)
{
    const Project p = Project::defaults();
    const Procedural procedural(p);
    const glm::vec3 at = surfacePoint(p, procedural.kernel);
    const SculptLayer empty(SculptLattice::ofGrid(GridGeometry::fromSettings(p.grid)));
    const DensityOnGrid onGrid = procedural.onGrid();
    for (auto _ : state) {
        SculptLayer layer = empty;
        benchmark::DoNotOptimize(applyDab(layer, {SculptTool::Carve, 0.3f, 1.0f, 0.5f}, {at}, onGrid));
    }
}
BENCHMARK(BM_SculptDab)->Unit(benchmark::kMillisecond);

// A dab, then the terrain made again as the studio's CPU mesher does after it (density, mesh, occlusion):
// an update of what the dab touched (0), or the whole terrain (1), as before updates.
void BM_SculptDabToMesh(benchmark::State& state)
{
    Project p = Project::defaults();
    const Procedural procedural(p);
    const glm::vec3 at = surfacePoint(p, procedural.kernel);
    SculptLayer layer(SculptLattice::ofGrid(GridGeometry::fromSettings(p.grid)));
    TerrainBuilder builder;
    builder.setUpdates(state.range(0) == 0);
    Mesh mesh;
    TerrainBuildStats stats;
    builder.build(p, mesh); // warm the buffers
    const DensityOnGrid onGrid = procedural.onGrid();
    double meshed = 0, occluded = 0;
    for (auto _ : state) {
        const SculptBox box = applyDab(layer, {SculptTool::Add, 0.3f, 0.2f, 0.5f}, {at}, onGrid);
        p.sculpt = SculptEdits::edited(p.sculpt, layer, box);
        stats = TerrainBuildStats{};
        builder.buildMesh(p, mesh, stats);
        builder.buildOcclusion(p, mesh, stats);
        meshed += double(stats.meshedBlocks) / double(stats.blocks);
        occluded += double(stats.occludedVertices) / double(std::max<size_t>(mesh.vertexCount(), 1));
        benchmark::DoNotOptimize(mesh.indices.data());
    }
    state.SetLabel(state.range(0) == 0 ? "update" : "whole");
    state.counters["triangles"] = double(mesh.triangleCount());
    state.counters["blocks meshed"] = benchmark::Counter(meshed, benchmark::Counter::kAvgIterations);
    state.counters["vertices occluded"] = benchmark::Counter(occluded, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_SculptDabToMesh)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

const QByteArray& projectBytes(bool sculpted)
{
    return defaultProjectBytes(sculpted);
}

void BM_ProjectLoadAndMesh(benchmark::State& state)
{
    const QByteArray& bytes = projectBytes(state.range(0) != 0);
    // For the CLI's timings (docs/benchmarks.md, "Sculpting"): the two projects as files.
    if (const QString dir = qEnvironmentVariable("STRATA_BENCH_PROJECTS_DIR"); !dir.isEmpty()) {
        QFile file(dir + (state.range(0) ? QStringLiteral("/strokes.strata.json") : QStringLiteral("/plain.strata.json")));
        if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size())
            state.SkipWithError("STRATA_BENCH_PROJECTS_DIR: the project could not be written");
    }
    TerrainBuilder builder;
    builder.setUpdates(false); // a project opened is built whole (the update would find the same layer)
    Mesh mesh;
    for (auto _ : state) {
        const ProjectLoad load = parseProject(bytes, QString());
        TerrainBuildStats stats;
        builder.buildMesh(*load.project, mesh, stats);
        builder.buildOcclusion(*load.project, mesh, stats);
        benchmark::DoNotOptimize(mesh.indices.data());
    }
    const ProjectLoad load = parseProject(bytes, QString());
    state.SetLabel(state.range(0) ? "1000 strokes" : "no strokes");
    state.counters["file MiB"] = double(bytes.size()) / (1024.0 * 1024.0);
    state.counters["blocks"] = load.project->sculpt.empty() ? 0.0 : double(load.project->sculpt.layer->blocks().size());
    state.counters["triangles"] = double(mesh.triangleCount());
}
BENCHMARK(BM_ProjectLoadAndMesh)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// The meshing and occlusion alone of the same two projects, read once before: what the strokes' extra
// surface costs by itself, beside what reading and adding the layer cost.
void BM_ProjectMesh(benchmark::State& state)
{
    const ProjectLoad load = parseProject(projectBytes(state.range(0) != 0), QString());
    TerrainBuilder builder;
    builder.setUpdates(false);
    Mesh mesh;
    for (auto _ : state) {
        TerrainBuildStats stats;
        builder.buildMesh(*load.project, mesh, stats);
        builder.buildOcclusion(*load.project, mesh, stats);
        benchmark::DoNotOptimize(mesh.indices.data());
    }
    state.SetLabel(state.range(0) ? "1000 strokes" : "no strokes");
    state.counters["triangles"] = double(mesh.triangleCount());
}
BENCHMARK(BM_ProjectMesh)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// The 1,000 strokes' layer encoded as a save, an autosave or an export writes an edited layer: halves in
// planes, deflated, base64.
void BM_SculptLayerEncode(benchmark::State& state)
{
    const ProjectLoad load = parseProject(projectBytes(true), QString());
    const SculptLayer& layer = *load.project->sculpt.layer;
    for (auto _ : state) benchmark::DoNotOptimize(sculptLayerToJson(layer));
    state.counters["blocks"] = double(layer.blocks().size());
}
BENCHMARK(BM_SculptLayerEncode)->Unit(benchmark::kMillisecond);

void BM_ProjectParse(benchmark::State& state)
{
    const QByteArray& bytes = projectBytes(state.range(0) != 0);
    for (auto _ : state) benchmark::DoNotOptimize(parseProject(bytes, QString()).project->sculpt.hash);
    state.SetLabel(state.range(0) ? "1000 strokes" : "no strokes");
}
BENCHMARK(BM_ProjectParse)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

} // namespace
} // namespace strata::bench
