# strata_render: OpenGL 4.3 core renderers that draw into whatever context is current and a framebuffer
# they are given. GL through libepoxy; no Qt GUI or widget headers (it must run headless through EGL).
add_library(strata_render STATIC
  HeadlessGlContext.cpp
  MeshPreviewRenderer.cpp
  ShaderProgram.cpp
)
target_include_directories(strata_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(strata_render PUBLIC strata_core strata_shaders PkgConfig::EPOXY PRIVATE strata_warnings)
