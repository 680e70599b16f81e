find_package(benchmark REQUIRED)

add_executable(strata_bench MesherBench.cpp BenchFields.cpp)
target_link_libraries(strata_bench PRIVATE strata_core benchmark::benchmark strata_warnings)

# Optional peer: VTK's vtkFlyingEdges3D on the same grids, when Debian's libvtk9-dev is installed.
find_package(VTK 9 QUIET COMPONENTS FiltersCore CommonCore CommonDataModel)
if(VTK_FOUND)
  add_executable(strata_bench_vtk VtkFlyingEdgesBench.cpp BenchFields.cpp)
  target_link_libraries(strata_bench_vtk PRIVATE strata_core benchmark::benchmark ${VTK_LIBRARIES})
  message(STATUS "strata_bench_vtk: comparing with VTK ${VTK_VERSION} Flying Edges")
endif()
