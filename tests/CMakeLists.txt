find_package(GTest REQUIRED)

# Core unit tests link only strata_core (and the bundled files, data only): no GL, no OpenImageIO start-up cost.
add_executable(strata_core_tests
  core/AmbientOcclusionTest.cpp
  core/Base64Test.cpp
  core/JsonStringFindTest.cpp
  core/LargeBufferTest.cpp
  core/ProjectCutTest.cpp
  core/ZlibDataTest.cpp
  core/BuildBudgetTest.cpp
  core/DensityTest.cpp
  core/DensitySimdTest.cpp
  core/FileOnDiskTest.cpp
  core/FloaterRemovalTest.cpp
  core/MarchingCubesTest.cpp
  core/MaterialTest.cpp
  core/MeshBlocksTest.cpp
  core/MeshExportTest.cpp
  core/MeshInputsTest.cpp
  core/NoiseVolumesTest.cpp
  core/OneRowTest.cpp
  core/ParamTableTest.cpp
  core/ParamTextTest.cpp
  core/ProjectChangeTest.cpp
  core/ProjectFileTest.cpp
  core/SculptLayerTest.cpp
  core/SculptRegionHashesTest.cpp
  core/TerrainBuilderTest.cpp
  core/TerrainUpdateTest.cpp
  core/TestFields.cpp
)
target_include_directories(strata_core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(strata_core_tests PRIVATE strata_core strata_resources GTest::gtest GTest::gtest_main strata_warnings)
target_compile_definitions(strata_core_tests PRIVATE
  STRATA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
include(GoogleTest)
# Tests that create GL contexts: under the asan preset leak checking is off for them, because Mesa's
# llvmpipe leaks JIT-compiled blocks at exit that no suppression can name (their frames have no module).
# Memory errors and undefined behaviour are still caught; the core tests keep leak checking.
set(STRATA_GL_TEST_ENV "ASAN_OPTIONS=detect_leaks=0")

# A gtest executable that draws headless (surfaceless EGL): `target` from `source` linked to `libraries`,
# told where the sources are (bundled projects, goldens), its tests run with STRATA_GL_TEST_ENV.
function(strata_headless_test target source)
  add_executable(${target} ${source})
  target_link_libraries(${target} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${target} PRIVATE STRATA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "${STRATA_GL_TEST_ENV}")
endfunction()
# Labels name the tests `make ci-strict` runs under the sanitizers: core (these and the save-kill loop), cli.
gtest_discover_tests(strata_core_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)

# Kill during save: a child saving over one file is killed with SIGKILL 200 times; the file and its .bak
# must each stay whole. The child is a helper of core alone (the CLI writes no projects).
add_executable(strata_save_kill_helper core/SaveKillHelper.cpp)
target_link_libraries(strata_save_kill_helper PRIVATE strata_core strata_warnings)
add_executable(strata_save_kill_tests core/SaveKillLoopTest.cpp)
target_link_libraries(strata_save_kill_tests PRIVATE strata_core GTest::gtest GTest::gtest_main strata_warnings)
target_compile_definitions(strata_save_kill_tests PRIVATE
  STRATA_SAVE_KILL_HELPER="$<TARGET_FILE:strata_save_kill_helper>")
add_dependencies(strata_save_kill_tests strata_save_kill_helper)
gtest_discover_tests(strata_save_kill_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60 LABELS core)

if(STRATA_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# render's shader plumbing that needs no GL context, and the GPU mesher's plain C++ parts (its block keys,
# pool sizing and tables).
add_executable(strata_render_tests render/ShaderSourceTest.cpp render/RenderStatusTest.cpp render/FrameBudgetTest.cpp
  render/MipChainTest.cpp
  render/GpuBlockKeysTest.cpp render/GpuMeshPoolsTest.cpp render/GpuMarchingCubesTablesTest.cpp)
target_link_libraries(strata_render_tests PRIVATE strata_render GTest::gtest GTest::gtest_main)
gtest_discover_tests(strata_render_tests DISCOVERY_TIMEOUT 60)

# Headless rendering (surfaceless EGL) and image files (OpenImageIO).
strata_headless_test(strata_offscreen_tests render/OffscreenRenderTest.cpp strata_image PkgConfig::OIIO)
# The project a PNG carries, in a chunk Strata writes and reads itself (no GL: the image files only).
strata_headless_test(strata_png_chunk_tests render/PngProjectChunkTest.cpp strata_image PkgConfig::OIIO)

# shaders/parallax.glsl against core's CPU reference, headless.
strata_headless_test(strata_parallax_tests render/ParallaxParityTest.cpp strata_render)

# Texture files: formats, precision, colour conversion, bad input.
strata_headless_test(strata_texture_tests render/TextureImageTest.cpp strata_image PkgConfig::OIIO)

# The studio's worker threads without a window (no display needed): the texture loader (cancelled when the
# studio exits) and the progressive terrain rebuild.
add_executable(strata_ui_tests ui/TextureLoaderTest.cpp ui/TerrainRebuilderTest.cpp)
target_link_libraries(strata_ui_tests PRIVATE strata_ui PkgConfig::OIIO Qt6::Test GTest::gtest GTest::gtest_main)
target_compile_definitions(strata_ui_tests PRIVATE STRATA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(strata_ui_tests DISCOVERY_TIMEOUT 60)

# The OCIO display pass against OCIO's CPU processor, headless.
strata_headless_test(strata_colour_tests render/ColourPipelineTest.cpp strata_render Qt6::Core)

# Golden renders of the bundled projects (tests/goldens, only read), headless. What they render when a
# comparison fails goes to the build tree, a folder per test (tests/golden-output/Suite.Test/); a missing
# golden is written to tests/goldens only with STRATA_UPDATE_GOLDENS=1 (tests/render/GoldenImage.h).
add_executable(strata_golden_tests render/GoldenRenderTest.cpp render/GoldenImage.cpp)
target_include_directories(strata_golden_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/render)
target_link_libraries(strata_golden_tests PRIVATE strata_image PkgConfig::OIIO GTest::gtest GTest::gtest_main)
target_compile_definitions(strata_golden_tests PRIVATE STRATA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  STRATA_GOLDEN_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/golden-output")
gtest_discover_tests(strata_golden_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "${STRATA_GL_TEST_ENV}")

# The strata binary run as a user runs it (no DISPLAY).
add_executable(strata_cli_tests cli/CliTest.cpp)
target_link_libraries(strata_cli_tests PRIVATE strata_image Qt6::Core GTest::gtest GTest::gtest_main)
# The subcommand and option tables, to check the help against them.
target_link_libraries(strata_cli_tests PRIVATE strata_cli)
target_compile_definitions(strata_cli_tests PRIVATE STRATA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  STRATA_BINARY="$<TARGET_FILE:strata>")
add_dependencies(strata_cli_tests strata)
gtest_discover_tests(strata_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "${STRATA_GL_TEST_ENV}"
  LABELS cli)

# GUI tests drive the real main window; they need an X server, so ctest starts a private Xvfb
# (Qt's offscreen platform has no working core-profile GL, see DESIGN.md).
find_program(XVFB_RUN xvfb-run REQUIRED)
set(STRATA_XVFB ${XVFB_RUN} -a -s "-screen 0 1600x1200x24")
# Leak checking off under asan as for the other GL tests (libdbus leaks too).
set(STRATA_GUI_TEST_ENV "QT_QPA_PLATFORM=xcb;ASAN_OPTIONS=detect_leaks=0")
# One GUI test executable: the window's library, QTest, the strata binary built first (some run the CLI).
function(strata_gui_test name target source timeout)
  add_executable(${target} ${source})
  target_link_libraries(${target} PRIVATE strata_ui Qt6::Test)
  target_compile_definitions(${target} PRIVATE STRATA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    STRATA_BINARY="$<TARGET_FILE:strata>")
  add_dependencies(${target} strata)
  add_test(NAME ${name} COMMAND ${STRATA_XVFB} $<TARGET_FILE:${target}>)
  set_tests_properties(${name} PROPERTIES TIMEOUT ${timeout} ENVIRONMENT "${STRATA_GUI_TEST_ENV}")
endfunction()
strata_gui_test(gui.MainWindow strata_gui_tests gui/MainWindowTest.cpp 300)
# Floater removal from the dock: the mesh without the floaters, the status bar's count, undo.
strata_gui_test(gui.FloaterStatus strata_floater_status_tests gui/FloaterStatusTest.cpp 300)
# The editor's flows: docks, undo, files, autosave and recovery, export, settings.
strata_gui_test(gui.Editor strata_editor_tests gui/EditorTest.cpp 400)
# The artist's first hour: files and their textures, keys, docks, the viewport's feedback.
strata_gui_test(gui.FirstHour strata_first_hour_tests gui/FirstHourTest.cpp 400)
# Sculpting: sculpt mode, a scripted stroke, its undo step, the layer saved.
strata_gui_test(gui.Sculpt strata_sculpt_tests gui/SculptTest.cpp 300)
# Two studios on one file: a save never writes silently over a file another program changed.
strata_gui_test(gui.FileConflict strata_file_conflict_tests gui/FileConflictTest.cpp 300)
# The frame at rest is drawn without blocking the event loop for more than a frame budget (issue 17).
strata_gui_test(gui.RestFrame strata_rest_frame_tests gui/RestFrameTest.cpp 300)
# File > Export Mesh: the dialog, the export off the GUI thread, Cancel, an unwritable folder.
strata_gui_test(gui.MeshExport strata_mesh_export_tests gui/MeshExportTest.cpp 300)
# The same window on a context too old for the renderers: a clear message, no crash.
add_test(NAME gui.OpenGLTooOld
  COMMAND ${STRATA_XVFB} $<TARGET_FILE:strata_gui_tests> anOldOpenGLIsNamedInsteadOfCrashing)
set_tests_properties(gui.OpenGLTooOld PROPERTIES TIMEOUT 120
  ENVIRONMENT "${STRATA_GUI_TEST_ENV};MESA_GL_VERSION_OVERRIDE=3.3")

# The scene target's antialiasing modes against each other, headless.
strata_headless_test(strata_antialiasing_tests render/AntialiasingTest.cpp strata_render)

# The terrain's scene in steps (the viewport's frame at rest) against the scene drawn whole; the shadow map's
# redraws.
strata_headless_test(strata_stepped_scene_tests render/SteppedSceneTest.cpp strata_render strata_image)

# GPU marching cubes against the CPU mesher, headless (llvmpipe here).
strata_headless_test(strata_gpu_terrain_tests render/GpuTerrainTest.cpp strata_render)
strata_headless_test(strata_gpu_floater_tests render/GpuFloaterTest.cpp strata_render)

# The one image export (render/ExportRender.h), headless.
strata_headless_test(strata_export_tests render/ExportRenderTest.cpp strata_image)

# The studio's screenshot export asks for the viewport's mesher (headless EGL, no window).
strata_headless_test(strata_screenshot_tests ui/ScreenshotExportTest.cpp strata_ui)

# The installed studio (packaging/CMakeLists.txt): cmake --install into a fresh prefix, then the binary run
# from elsewhere, the desktop entry, icons, MIME type and man page checked (tests/packaging/install-tree.sh).
add_test(NAME packaging.InstallTree
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/packaging/install-tree.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(packaging.InstallTree PROPERTIES TIMEOUT 300 ENVIRONMENT "${STRATA_GL_TEST_ENV}")
