// Optional peer benchmark: VTK's vtkFlyingEdges3D (Schroeder et al. 2015) on the same standard fields,
// with normals, so `make bench` can put Strata's mesher and the fastest CPU peer side by side in one run.
// Linked into strata_bench only when Debian's libvtk9-dev is installed; this file is compiled as C++17
// because VTK 9.1's headers are not valid C++20.

#include "BenchFields.h"

#include <benchmark/benchmark.h>

#include <vtkFloatArray.h>
#include <vtkFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkSmartPointer.h>

#include <thread>

namespace strata::bench {
namespace {
const char* const kFields[] = {"sphere256", "gyroid256", "cascades"};
} // namespace

// Registered by MesherBench.cpp next to Strata's own meshing benchmark.
void BM_VtkFlyingEdges(benchmark::State& state)
{
    const RawField f = rawStandardField(kFields[state.range(0)]);
    vtkSMPTools::Initialize(int(state.range(1)));
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->SetDimensions(f.points[0], f.points[1], f.points[2]);
    image->SetOrigin(f.origin[0], f.origin[1], f.origin[2]);
    image->SetSpacing(f.spacing[0], f.spacing[1], f.spacing[2]);
    auto values = vtkSmartPointer<vtkFloatArray>::New();
    values->SetNumberOfTuples(vtkIdType(f.count));
    std::copy(f.values, f.values + f.count, values->GetPointer(0));
    values->SetName("density");
    image->GetPointData()->SetScalars(values);
    auto fe = vtkSmartPointer<vtkFlyingEdges3D>::New();
    fe->SetInputData(image);
    fe->SetValue(0, 0.0);
    fe->ComputeNormalsOn();
    fe->ComputeGradientsOff();
    fe->ComputeScalarsOff();
    fe->Update(); // warm
    for (auto _ : state) {
        fe->Modified();
        fe->Update();
        benchmark::DoNotOptimize(fe->GetOutput()->GetNumberOfPolys());
    }
    state.SetLabel(std::string(kFields[state.range(0)]) + " (VTK " + vtkSMPTools::GetBackend() + ")");
    state.counters["triangles"] = double(fe->GetOutput()->GetNumberOfPolys());
    state.counters["vertices"] = double(fe->GetOutput()->GetNumberOfPoints());
}

} // namespace strata::bench
