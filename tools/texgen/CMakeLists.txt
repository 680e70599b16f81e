# strata_texgen regenerates resources/textures: build/release/tools/texgen/strata_texgen resources/textures
add_executable(strata_texgen TextureGenerator.cpp)
target_link_libraries(strata_texgen PRIVATE PkgConfig::OIIO)
