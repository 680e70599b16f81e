find_package(benchmark REQUIRED)

add_library(strata_bench_fields STATIC BenchFields.cpp)
target_link_libraries(strata_bench_fields PUBLIC strata_core PRIVATE strata_warnings)

add_executable(strata_bench MesherBench.cpp)
target_link_libraries(strata_bench PRIVATE strata_bench_fields benchmark::benchmark strata_warnings)

# Optional peer: VTK's vtkFlyingEdges3D on the same grids, when Debian's libvtk9-dev is installed.
find_package(VTK 9 QUIET COMPONENTS FiltersCore CommonCore CommonDataModel)
if(VTK_FOUND)
  add_executable(strata_bench_vtk VtkFlyingEdgesBench.cpp)
  target_link_libraries(strata_bench_vtk PRIVATE strata_bench_fields benchmark::benchmark ${VTK_LIBRARIES})
  set_target_properties(strata_bench_vtk PROPERTIES CXX_STANDARD 17)
  message(STATUS "strata_bench_vtk: comparing with VTK ${VTK_VERSION} Flying Edges")
endif()
