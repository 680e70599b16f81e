# strata_core: the project model, the density model, CPU marching cubes, mesh export, the JSON format.
# Depends on C++20, GLM and QtCore, for the mesh formats tinygltf and meshoptimizer, for the sculpt layer
# libdeflate: no GL, no widgets.
add_library(strata_core STATIC
  AmbientOcclusion.cpp
  AmbientOcclusionField.cpp
  AmbientOcclusionReference.cpp
  DensityEvaluation.cpp
  DensityKernel.cpp
  DensitySimdBaseline.cpp
  DensitySimdKernel.cpp
  FileOnDisk.cpp
  FloaterRemoval.cpp
  JsonPath.cpp
  JsonStringFind.cpp
  LargeBuffer.cpp
  MarchingCubesMesher.cpp
  MeshBlocks.cpp
  MeshExport.cpp
  MeshInputs.cpp
  MeshTopology.cpp
  NoiseVolumes.cpp
  OrbitCamera.cpp
  ParamReference.cpp
  MaterialLayout.cpp
  MaterialPresets.cpp
  ParallaxReference.cpp
  ParamTable.cpp
  ParamText.cpp
  ProjectChange.cpp
  Project.cpp
  ShapeMesh.cpp
  ProjectReader.cpp
  ProjectWriter.cpp
  RegularFile.cpp
  StoredPath.cpp
  BuildBudget.cpp
  ScalarField.cpp
  SculptBrush.cpp
  SculptLayer.cpp
  SculptLayerJson.cpp
  SculptRegionHashes.cpp
  Base64.cpp
  ZlibData.cpp
  SculptScript.cpp
  ProgressiveBuild.cpp
  TerrainBuilder.cpp
  TerrainPick.cpp
)
target_include_directories(strata_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/shaders)
target_link_libraries(strata_core PUBLIC Qt6::Core glm::glm Threads::Threads PRIVATE strata_warnings)
# libdeflate: the sculpt layer's zlib data (core/ZlibData.h). PkgConfig here too: the fuzz and core-only
# builds reach this file before the top level finds it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(DEFLATE REQUIRED IMPORTED_TARGET libdeflate)
target_link_libraries(strata_core PRIVATE PkgConfig::DEFLATE)
target_compile_definitions(strata_core PUBLIC GLM_FORCE_XYZW_ONLY QT_NO_KEYWORDS)

# The SIMD density (DensitySimdKernel): one program built per instruction set and chosen at run time. The
# AVX2 unit gets its flags alone, so nothing else in core assumes AVX2; 32-byte vectors in the baseline
# unit never cross a call that is not inlined, so GCC's note on their pre-AVX passing convention is noise.
set_source_files_properties(DensitySimdBaseline.cpp PROPERTIES COMPILE_OPTIONS "-Wno-psabi")
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  target_sources(strata_core PRIVATE DensitySimdAvx2.cpp)
  set_source_files_properties(DensitySimdAvx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
endif()

# glTF export (GltfExport.cpp) through tinygltf, a library of its own in Debian (libtinygltf-dev).
find_package(TinyGLTF REQUIRED)
target_sources(strata_core PRIVATE GltfExport.cpp)
target_link_libraries(strata_core PRIVATE TinyGLTF::TinyGLTF)
set_source_files_properties(GltfExport.cpp PROPERTIES COMPILE_DEFINITIONS STRATA_VERSION="${PROJECT_VERSION}")

# Levels of detail for export (MeshSimplify.cpp) through meshoptimizer (libmeshoptimizer-dev).
find_package(meshoptimizer REQUIRED)
target_sources(strata_core PRIVATE MeshSimplify.cpp)
target_link_libraries(strata_core PRIVATE meshoptimizer::meshoptimizer)

# Volumes for export (VolumeExport.cpp) through OpenVDB (libopenvdb-dev): a library of its own, so that only
# VolumeExport.cpp compiles OpenVDB's headers, and only what exports (the CLI, the studio: ExportMesh.cpp,
# the one mesh export) links it and TBB.
list(APPEND CMAKE_MODULE_PATH /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/OpenVDB)
find_package(OpenVDB REQUIRED COMPONENTS openvdb)
add_library(strata_volume STATIC VolumeExport.cpp ExportMesh.cpp)
target_link_libraries(strata_volume PUBLIC strata_core PRIVATE OpenVDB::openvdb strata_warnings)
target_compile_definitions(strata_volume PRIVATE STRATA_VERSION="${PROJECT_VERSION}")
