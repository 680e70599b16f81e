// make bench: CPU meshing of the standard fields (density evaluation timed apart), density evaluation
// and ambient occlusion of the default cascades project. Buffers are reused between iterations, as the
// GUI reuses them between rebuilds.

#include "BenchFields.h"

#include "ScalarField.h"

#include "AmbientOcclusion.h"
#include "DensityEvaluation.h"
#include "MarchingCubesMesher.h"
#include "ParallelFor.h"
#include "Project.h"

#include <benchmark/benchmark.h>

#include <thread>

namespace strata::bench {
namespace {

const char* const kFields[] = {"sphere256", "gyroid256", "cascades"};

void BM_Mesh(benchmark::State& state)
{
    const ScalarField& f = standardField(kFields[state.range(0)]);
    const int threads = int(state.range(1));
    MarchingCubesMesher mesher;
    Mesh mesh;
    mesher.meshInto(f, {threads, 48}, mesh); // warm the buffers
    for (auto _ : state) {
        mesher.meshInto(f, {threads, 48}, mesh);
        benchmark::DoNotOptimize(mesh.indices.data());
    }
    state.SetLabel(kFields[state.range(0)]);
    state.counters["triangles"] = double(mesh.triangleCount());
    state.counters["vertices"] = double(mesh.vertexCount());
    state.counters["Mvoxels/s"] =
        benchmark::Counter(double(f.values.size()) * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
}

void meshArgs(benchmark::internal::Benchmark* b)
{
    const int all = resolveThreadCount(0);
    for (int field = 0; field < 3; ++field) {
        b->Args({field, 1});
        if (all > 1) b->Args({field, all});
    }
    b->ArgNames({"field", "threads"});
}
BENCHMARK(BM_Mesh)->Apply(meshArgs)->Unit(benchmark::kMillisecond)->UseRealTime();

// The default project's density (cascades with its five noise octaves) on its 145 x 385 x 145 grid.
void BM_DensityDefaultProject(benchmark::State& state)
{
    const Project p = Project::defaults();
    const DensityKernel density(p.density);
    const GridGeometry g = GridGeometry::fromSettings(p.grid);
    ScalarField field;
    evaluateDensity(density, g, field, int(state.range(0)));
    for (auto _ : state) {
        evaluateDensity(density, g, field, int(state.range(0)));
        benchmark::DoNotOptimize(field.values.data());
    }
    state.counters["Mvoxels/s"] =
        benchmark::Counter(double(g.pointCount()) * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_DensityDefaultProject)->Arg(1)->Arg(0)->ArgName("threads")->Unit(benchmark::kMillisecond)->UseRealTime();

// Meshing the default project's field (with noise), for the density-versus-meshing ratio.
void BM_MeshDefaultProject(benchmark::State& state)
{
    const Project p = Project::defaults();
    ScalarField field;
    evaluateDensity(DensityKernel(p.density), GridGeometry::fromSettings(p.grid), field);
    MarchingCubesMesher mesher;
    Mesh mesh;
    mesher.meshInto(field, {int(state.range(0)), 48}, mesh);
    for (auto _ : state) {
        mesher.meshInto(field, {int(state.range(0)), 48}, mesh);
        benchmark::DoNotOptimize(mesh.indices.data());
    }
    state.counters["triangles"] = double(mesh.triangleCount());
}
BENCHMARK(BM_MeshDefaultProject)->Arg(1)->Arg(0)->ArgName("threads")->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_AmbientOcclusionDefaultProject(benchmark::State& state)
{
    const Project p = Project::defaults();
    const DensityKernel density(p.density);
    ScalarField field;
    evaluateDensity(density, GridGeometry::fromSettings(p.grid), field);
    MarchingCubesMesher mesher;
    Mesh mesh = mesher.mesh(field);
    for (auto _ : state) {
        computeAmbientOcclusion(field, density, p.ao, mesh, 0);
        benchmark::DoNotOptimize(mesh.ao.data());
    }
    state.counters["vertices"] = double(mesh.vertexCount());
}
BENCHMARK(BM_AmbientOcclusionDefaultProject)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

} // namespace
} // namespace strata::bench

BENCHMARK_MAIN();
