find_package(GTest REQUIRED)

# Core unit tests link only strata_core: no GL, no OpenImageIO start-up cost.
add_executable(strata_core_tests
  core/AmbientOcclusionTest.cpp
  core/DensityTest.cpp
  core/MarchingCubesTest.cpp
  core/MeshExportTest.cpp
  core/NoiseVolumesTest.cpp
  core/ParamTableTest.cpp
  core/ProjectFileTest.cpp
  core/TestFields.cpp
)
target_include_directories(strata_core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(strata_core_tests PRIVATE strata_core GTest::gtest GTest::gtest_main strata_warnings)
target_compile_definitions(strata_core_tests PRIVATE
  STRATA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
include(GoogleTest)
gtest_discover_tests(strata_core_tests DISCOVERY_TIMEOUT 60)

if(STRATA_BUILD_BENCH)
  add_subdirectory(bench)
endif()
