# libFuzzer targets (see fuzz/run). Configure a separate tree with clang:
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -DDONUT_FUZZ=ON   (or: cmake --preset fuzz)
#   cmake --build build-fuzz --target ramp_fuzz options_fuzz render_fuzz input_fuzz mesh_fuzz
# The core sources are compiled again here, with coverage instrumentation for the fuzzer and
# AddressSanitizer + UndefinedBehaviorSanitizer; the rest of the tree is left as it is.

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "DONUT_FUZZ needs clang (libFuzzer): configure with CC=clang CXX=clang++")
endif()

set(DONUT_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=all
                          -fno-omit-frame-pointer)

# Every layer's sources but the view's (src/CMakeLists.txt gathers them).
get_property(donut_core_sources GLOBAL PROPERTY DONUT_CORE_SOURCES)
find_package(PNG REQUIRED)  # the files layer's PNG snapshots
add_library(donut_core_fuzz STATIC ${donut_core_sources})
target_include_directories(donut_core_fuzz PUBLIC "${PROJECT_SOURCE_DIR}/include"
                                                  "${DONUT_GENERATED_DIR}")
target_link_libraries(donut_core_fuzz PUBLIC donut_project_options
                                      PRIVATE CLI11::CLI11 donut_tomlplusplus donut_assimp PNG::PNG)
target_compile_options(donut_core_fuzz PUBLIC -fsanitize=fuzzer-no-link ${DONUT_FUZZ_SANITIZERS})
target_link_options(donut_core_fuzz PUBLIC ${DONUT_FUZZ_SANITIZERS})

foreach(name ramp_fuzz options_fuzz render_fuzz input_fuzz mesh_fuzz)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE donut_core_fuzz)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/fuzz")
endforeach()

# Source-based coverage of the corpora (fuzz/run --coverage): the same targets built with
# clang's coverage mapping instead of the sanitizers. Not built by default.
add_library(donut_core_fuzz_cov STATIC EXCLUDE_FROM_ALL ${donut_core_sources})
target_include_directories(donut_core_fuzz_cov PUBLIC "${PROJECT_SOURCE_DIR}/include"
                                                      "${DONUT_GENERATED_DIR}")
target_link_libraries(donut_core_fuzz_cov PUBLIC donut_project_options
                                          PRIVATE CLI11::CLI11 donut_tomlplusplus donut_assimp PNG::PNG)
target_compile_options(donut_core_fuzz_cov PUBLIC -fsanitize=fuzzer-no-link
                       -fprofile-instr-generate -fcoverage-mapping)
target_link_options(donut_core_fuzz_cov PUBLIC -fprofile-instr-generate)
foreach(name ramp_fuzz options_fuzz render_fuzz input_fuzz mesh_fuzz)
  add_executable(${name}_cov EXCLUDE_FROM_ALL ${name}.cpp)
  target_link_libraries(${name}_cov PRIVATE donut_core_fuzz_cov)
  target_link_options(${name}_cov PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name}_cov PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/fuzz")
endforeach()
