find_package(benchmark REQUIRED)

add_executable(strata_bench MesherBench.cpp BenchFields.cpp ExportBench.cpp FloaterBench.cpp SculptBench.cpp SculptedProject.cpp)
target_link_libraries(strata_bench PRIVATE strata_core strata_volume benchmark::benchmark strata_warnings)

# Optional peer in the same binary, so one run measures both: VTK's vtkFlyingEdges3D on the same grids,
# when Debian's libvtk9-dev is installed.
find_package(VTK 9 QUIET COMPONENTS FiltersCore CommonCore CommonDataModel)
if(VTK_FOUND)
  target_sources(strata_bench PRIVATE VtkFlyingEdgesBench.cpp)
  set_source_files_properties(VtkFlyingEdgesBench.cpp PROPERTIES COMPILE_OPTIONS "-std=c++17")
  target_link_libraries(strata_bench PRIVATE ${VTK_LIBRARIES})
  target_compile_definitions(strata_bench PRIVATE STRATA_HAVE_VTK_PEER)
  message(STATUS "strata_bench: with the VTK ${VTK_VERSION} Flying Edges peer")
endif()

# GPU marching cubes and the terrain frame, headless (EGL). A binary of its own: `make bench` runs both.
# The material view's frame per technique is in it too.
add_executable(strata_gpu_bench GpuTerrainBench.cpp MaterialBench.cpp GpuFloaterBench.cpp)
target_link_libraries(strata_gpu_bench PRIVATE strata_image benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(strata_gpu_bench PRIVATE STRATA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# A project loaded, meshed and rendered as `strata render` does it, sculpted or not (issue 15). Its own
# binary: each export makes and ends a GL context of its own, which would end strata_gpu_bench's.
add_executable(strata_export_bench ExportImageBench.cpp SculptedProject.cpp)
target_link_libraries(strata_export_bench PRIVATE strata_image benchmark::benchmark benchmark::benchmark_main strata_warnings)
