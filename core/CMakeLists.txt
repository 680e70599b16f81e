# strata_core: the project model, the density model, CPU marching cubes, mesh export, the JSON format.
# Depends on C++20, GLM and QtCore only: no GL, no widgets.
add_library(strata_core STATIC
  AmbientOcclusion.cpp
  AmbientOcclusionField.cpp
  AmbientOcclusionReference.cpp
  DensityEvaluation.cpp
  DensityKernel.cpp
  FileOnDisk.cpp
  JsonPath.cpp
  MarchingCubesMesher.cpp
  MeshExport.cpp
  NoiseVolumes.cpp
  OrbitCamera.cpp
  ParamReference.cpp
  MaterialLayout.cpp
  MaterialPresets.cpp
  ParallaxReference.cpp
  ParamTable.cpp
  Project.cpp
  ShapeMesh.cpp
  ProjectReader.cpp
  ProjectWriter.cpp
  RegularFile.cpp
  StoredPath.cpp
  BuildBudget.cpp
  ScalarField.cpp
  TerrainBuilder.cpp
)
target_include_directories(strata_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/shaders)
target_link_libraries(strata_core PUBLIC Qt6::Core glm::glm Threads::Threads PRIVATE strata_warnings)
target_compile_definitions(strata_core PUBLIC GLM_FORCE_XYZW_ONLY QT_NO_KEYWORDS)
