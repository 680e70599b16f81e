// make bench: CPU meshing of the standard fields (density evaluation timed apart), density evaluation
// and ambient occlusion of the default cascades project. Buffers are reused between iterations, as the
// GUI reuses them between rebuilds.

#include "BenchFields.h"

#include "ScalarField.h"

#include "AmbientOcclusion.h"
#include "AmbientOcclusionReference.h"
#include "DensityEvaluation.h"
#include "MarchingCubesMesher.h"
#include "ParallelFor.h"
#include "Project.h"

#include <benchmark/benchmark.h>

#include <thread>
#include <vector>

namespace strata::bench {

#ifdef STRATA_HAVE_VTK_PEER
void BM_VtkFlyingEdges(benchmark::State& state); // VtkFlyingEdgesBench.cpp
#endif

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

// Strata and (when built with it) VTK's Flying Edges alternate field by field and thread count by
// thread count, so a slow patch of this shared machine hits both sides of a ratio alike.
void registerMeshing()
{
    std::vector<int> threadCounts{1};
    if (resolveThreadCount(0) > 1) threadCounts.push_back(resolveThreadCount(0));
    for (int field = 0; field < 3; ++field) {
        for (int threads : threadCounts) {
            benchmark::RegisterBenchmark("BM_Mesh", BM_Mesh)
                ->Args({field, threads})
                ->ArgNames({"field", "threads"})
                ->Unit(benchmark::kMillisecond)
                ->UseRealTime();
#ifdef STRATA_HAVE_VTK_PEER
            benchmark::RegisterBenchmark("BM_VtkFlyingEdges", BM_VtkFlyingEdges)
                ->Args({field, threads})
                ->ArgNames({"field", "threads"})
                ->Unit(benchmark::kMillisecond)
                ->UseRealTime();
#endif
        }
    }
}

// The default project's density (cascades with its five noise octaves) on its 145 x 385 x 145 grid, by
// evaluate(kernel, grid, field, threads); the field's buffer is reused between iterations.
template <class Evaluate> void timeDefaultProjectDensity(benchmark::State& state, Evaluate evaluate)
{
    const Project p = Project::defaults();
    const DensityKernel density(p.density);
    const GridGeometry g = GridGeometry::fromSettings(p.grid);
    ScalarField field;
    evaluate(density, g, field, int(state.range(0)));
    for (auto _ : state) {
        evaluate(density, g, field, int(state.range(0)));
        benchmark::DoNotOptimize(field.values.data());
    }
    state.counters["Mvoxels/s"] =
        benchmark::Counter(double(g.pointCount()) * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
}

// What the studio and `strata render` run: the SIMD density on the fastest target this CPU has.
void BM_DensityDefaultProject(benchmark::State& state)
{
    timeDefaultProjectDensity(state, [](const DensityKernel& d, const GridGeometry& g, ScalarField& f, int t) {
        evaluateDensity(d, g, f, t);
    });
}
BENCHMARK(BM_DensityDefaultProject)
    ->Arg(1)
    ->Arg(0)
    ->ArgName("threads")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The scalar kernel, one sample a call: the path BM_DensityDefaultProject took before the SIMD density,
// kept so one run measures the ratio.
void BM_DensityDefaultProjectScalar(benchmark::State& state)
{
    timeDefaultProjectDensity(state, [](const DensityKernel& d, const GridGeometry& g, ScalarField& f, int t) {
        evaluateDensityScalar(d, g, f, t);
    });
}
BENCHMARK(BM_DensityDefaultProjectScalar)
    ->Arg(1)
    ->Arg(0)
    ->ArgName("threads")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The SIMD density on the build's baseline target (x86-64-v2: two SSE halves), what a CPU without AVX2
// runs.
void BM_DensityDefaultProjectBaselineSimd(benchmark::State& state)
{
    timeDefaultProjectDensity(state, [](const DensityKernel& d, const GridGeometry& g, ScalarField& f, int t) {
        evaluateDensity(DensitySimdKernel(d, SimdTarget::Baseline), g, f, t);
    });
}
BENCHMARK(BM_DensityDefaultProjectBaselineSimd)
    ->Arg(1)
    ->Arg(0)
    ->ArgName("threads")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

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
BENCHMARK(BM_MeshDefaultProject)
    ->Arg(1)
    ->Arg(0)
    ->ArgName("threads")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Per-vertex AO of the default project's mesh (threads: 0 is all cores), its buffers kept between
// iterations as TerrainBuilder keeps them; `Reference` is the first implementation
// (core/AmbientOcclusionReference.h), in the same binary so the ratio is measured in one run.
template <class Compute> void aoDefaultProject(benchmark::State& state, Compute&& compute)
{
    const Project p = Project::defaults();
    const DensityKernel density(p.density);
    ScalarField field;
    evaluateDensity(density, GridGeometry::fromSettings(p.grid), field);
    MarchingCubesMesher mesher;
    Mesh mesh = mesher.mesh(field);
    for (auto _ : state) {
        compute(field, p.ao, mesh);
        benchmark::DoNotOptimize(mesh.ao.data());
    }
    state.counters["vertices"] = double(mesh.vertexCount());
}
void BM_AmbientOcclusionDefaultProject(benchmark::State& state)
{
    AoWorkspace workspace;
    aoDefaultProject(state, [&](const ScalarField& f, const AoSettings& ao, Mesh& m) {
        computeAmbientOcclusion(f, ao, m, workspace, int(state.range(0)));
    });
}
void BM_AmbientOcclusionDefaultProjectReference(benchmark::State& state)
{
    aoDefaultProject(state, [&](const ScalarField& f, const AoSettings& ao, Mesh& m) {
        computeAmbientOcclusionReference(f, ao, m, int(state.range(0)));
    });
}
BENCHMARK(BM_AmbientOcclusionDefaultProject)
    ->Arg(0)
    ->Arg(1)
    ->ArgName("threads")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);
BENCHMARK(BM_AmbientOcclusionDefaultProjectReference)
    ->Arg(0)
    ->Arg(1)
    ->ArgName("threads")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);

} // namespace
} // namespace strata::bench

int main(int argc, char** argv)
{
    strata::bench::registerMeshing();
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
