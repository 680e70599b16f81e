# libFuzzer targets of core, built by the "fuzz" preset (STRATA_FUZZ: core, the bundled resources and
# these only, with clang's -fsanitize=fuzzer,address,undefined). Run them with `make fuzz` / `make fuzz-ci`.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "STRATA_FUZZ needs clang (libFuzzer); configure with the fuzz preset")
endif()

# The project reader and the --set parser, with a save -> load -> save round trip (see the file's header).
add_executable(strata_project_fuzz ProjectReaderFuzz.cpp)
target_compile_options(strata_project_fuzz PRIVATE -fsanitize=fuzzer)
target_link_options(strata_project_fuzz PRIVATE -fsanitize=fuzzer)
target_link_libraries(strata_project_fuzz PRIVATE strata_core strata_resources strata_warnings)
