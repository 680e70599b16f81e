# strata_ui: the main window, the viewport widget, (later) docks, undo commands, settings and dialogs.
# Wires widgets to the project model and the renderers; holds no rendering or density math.
add_library(strata_ui STATIC
  MainWindow.cpp
  StudioApp.cpp
  TerrainRebuilder.cpp
  TextureLoader.cpp
  TerrainViewport.cpp
)
target_include_directories(strata_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(strata_ui PUBLIC strata_render strata_image strata_core strata_resources
  Qt6::Widgets Qt6::OpenGLWidgets PRIVATE strata_warnings)
