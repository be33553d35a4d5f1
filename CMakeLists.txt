cmake_minimum_required(VERSION 3.25)  # CMakePresets.json version 6; Debian 12 has 3.25.1
project(donut-tui VERSION 0.1.0 DESCRIPTION "A lit, spinning ASCII torus you steer from the keyboard"
        LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(CTest)  # BUILD_TESTING, ON unless a packager turns it off

option(DONUT_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(DONUT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DONUT_BUILD_TESTS "Build the tests" ${BUILD_TESTING})
option(DONUT_BUILD_BENCHMARKS "Build the benchmarks (needs Google Benchmark)" ON)
option(DONUT_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(DONUT_STATIC_RUNTIME "Link libstdc++ and libgcc into donut-tui, for a faster start" OFF)
# The man page and the completion are written by running donut-tui-docs, a program built here:
# cross-compiled, it runs through CMAKE_CROSSCOMPILING_EMULATOR, or not at all without one.
if(CMAKE_CROSSCOMPILING AND NOT CMAKE_CROSSCOMPILING_EMULATOR)
  set(donut_docs_default OFF)
else()
  set(donut_docs_default ON)
endif()
option(DONUT_BUILD_DOCS "Write the man page and the bash completion (runs donut-tui-docs)"
       ${donut_docs_default})

include(GNUInstallDirs)
include(cmake/CompilerWarnings.cmake)

set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_CXX_EXTENSIONS OFF)  # -std=c++20, not gnu++20

# Everything compiles with the same standard, warnings and sanitizers.
add_library(donut_project_options INTERFACE)
target_compile_features(donut_project_options INTERFACE cxx_std_20)
donut_set_warnings(donut_project_options)
if(DONUT_SANITIZE)
  target_compile_options(donut_project_options INTERFACE -fsanitize=address,undefined
                                                         -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(donut_project_options INTERFACE -fsanitize=address,undefined)
endif()

find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)  # Debian: nlohmann-json3-dev
find_package(Threads REQUIRED)  # the recording's drain thread
# toml++ reads the config file (Debian: libtomlplusplus-dev). Compiled in from its headers rather
# than linked to its shared library: a copy of the binary on its own still runs, and the static
# C++ runtime stays the only one in the process.
find_package(tomlplusplus 3 CONFIG REQUIRED)
get_target_property(DONUT_TOMLPLUSPLUS_INCLUDE_DIRS tomlplusplus::tomlplusplus
                    INTERFACE_INCLUDE_DIRECTORIES)
add_library(donut_tomlplusplus INTERFACE)
target_include_directories(donut_tomlplusplus SYSTEM INTERFACE ${DONUT_TOMLPLUSPLUS_INCLUDE_DIRS})
target_compile_definitions(donut_tomlplusplus INTERFACE TOML_HEADER_ONLY=1
                                                        TOML_ENABLE_FORMATTERS=0)
# Model files (--model) are read through Open Asset Import Library (Debian: libassimp-dev):
# its headers at build time, its library (by its soname) loaded with dlopen when a model is read,
# so that a run without one does not pay for loading it and the C++ runtime it brings.
find_package(assimp CONFIG REQUIRED)
get_target_property(DONUT_ASSIMP_INCLUDE_DIRS assimp::assimp INTERFACE_INCLUDE_DIRECTORIES)
get_target_property(DONUT_ASSIMP_SONAME assimp::assimp IMPORTED_SONAME_NONE)
if(NOT DONUT_ASSIMP_SONAME)
  set(DONUT_ASSIMP_SONAME libassimp.so.5)
endif()
add_library(donut_assimp INTERFACE)
target_include_directories(donut_assimp SYSTEM INTERFACE ${DONUT_ASSIMP_INCLUDE_DIRS})
target_compile_definitions(donut_assimp INTERFACE DONUT_ASSIMP_LIBRARY="${DONUT_ASSIMP_SONAME}")
target_link_libraries(donut_assimp INTERFACE ${CMAKE_DL_LIBS})
set(CURSES_NEED_NCURSES TRUE)
set(CURSES_NEED_WIDE TRUE)
find_package(Curses REQUIRED)
add_library(donut_ncursesw INTERFACE)
target_include_directories(donut_ncursesw INTERFACE ${CURSES_INCLUDE_DIRS})
target_link_libraries(donut_ncursesw INTERFACE ${CURSES_LIBRARIES})
target_compile_definitions(donut_ncursesw INTERFACE NCURSES_WIDECHAR=1 _XOPEN_SOURCE_EXTENDED=1)

set(DONUT_INSTALLED_DATA_DIR "${CMAKE_INSTALL_FULL_DATADIR}/donut-tui")
set(DONUT_GENERATED_DIR "${CMAKE_CURRENT_BINARY_DIR}/generated")
configure_file(src/options/version.hpp.in "${DONUT_GENERATED_DIR}/donut/version.hpp" @ONLY)
configure_file(src/ramps/install_paths.hpp.in "${DONUT_GENERATED_DIR}/donut/install_paths.hpp"
               @ONLY)

# With CMAKE_CXX_CLANG_TIDY (the ci preset sets it), clang-tidy checks the program's sources in
# src/ as they compile, with the checks in .clang-tidy, and a finding fails the build. The
# compiler's own warnings are the compiler's to give (clang knows some of GCC's options not, and
# -Werror would make its own warnings errors). The tests, benchmarks and fuzzers are not checked.
if(CMAKE_CXX_CLANG_TIDY)
  list(APPEND CMAKE_CXX_CLANG_TIDY --quiet --extra-arg=-Wno-unknown-warning-option
       --extra-arg=-Wno-error)
endif()

# The layers, each a static library in its own folder (src/CMakeLists.txt says which links
# which); donut_core is all of them but the view, for the tests and tools.
add_subdirectory(src)

# donut-tui, the program scripts/run starts and cmake --install installs, has no fault hook.
add_executable(donut-tui src/main.cpp src/view/fault_injection.cpp)
target_link_libraries(donut-tui PRIVATE donut_app donut_view)
set_target_properties(donut-tui PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
# The C++ runtime linked in, not loaded: the dynamic loader's symbol lookups for libstdc++ are
# most of what starting donut-tui costs beyond starting any process. (Not with the sanitizers,
# whose runtime expects to find it shared.)
function(donut_link_runtime target)
  if(DONUT_STATIC_RUNTIME AND NOT DONUT_SANITIZE)
    target_link_options(${target} PRIVATE -static-libstdc++ -static-libgcc)
  endif()
endfunction()
donut_link_runtime(donut-tui)

# The ramps sit next to the executable in the build tree, as they do under share/ when installed.
file(GLOB DONUT_RAMP_FILES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/assets/ramps/*.ramp")
set(DONUT_BUILD_RAMPS "")
foreach(ramp IN LISTS DONUT_RAMP_FILES)
  get_filename_component(name "${ramp}" NAME)
  set(copy "${CMAKE_BINARY_DIR}/assets/ramps/${name}")
  add_custom_command(OUTPUT "${copy}" COMMAND ${CMAKE_COMMAND} -E copy "${ramp}" "${copy}"
                     DEPENDS "${ramp}" COMMENT "Copying ramp ${name}")
  list(APPEND DONUT_BUILD_RAMPS "${copy}")
endforeach()
# A ramp file taken out of assets/ must not linger in the build tree's copy.
file(GLOB DONUT_COPIED_RAMPS "${CMAKE_BINARY_DIR}/assets/ramps/*.ramp")
foreach(copy IN LISTS DONUT_COPIED_RAMPS)
  if(NOT copy IN_LIST DONUT_BUILD_RAMPS)
    file(REMOVE "${copy}")
  endif()
endforeach()
add_custom_target(donut_assets ALL DEPENDS ${DONUT_BUILD_RAMPS})
add_dependencies(donut-tui donut_assets)

# The same program with DONUT_TUI_FAULT, for the exit-path tests only; never installed.
if(DONUT_BUILD_TESTS)
  add_executable(donut-tui-faults src/main.cpp src/view/fault_injection.cpp)
  target_link_libraries(donut-tui-faults PRIVATE donut_app donut_view)
  target_compile_definitions(donut-tui-faults PRIVATE DONUT_FAULT_INJECTION=1)
  donut_link_runtime(donut-tui-faults)
  set_target_properties(donut-tui-faults PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
  add_dependencies(donut-tui-faults donut_assets)
endif()

# The man page and the bash completion, written from the option, key and mode tables by a helper
# that is not installed (doc/ holds the man page's prose).
add_executable(donut-tui-docs src/tools/donut_docs.cpp)
target_link_libraries(donut-tui-docs PRIVATE donut_core)
set(DONUT_DOC_DIR "${CMAKE_BINARY_DIR}/doc")
set(DONUT_MAN_PAGE "${DONUT_DOC_DIR}/donut-tui.1")
set(DONUT_COMPLETION "${DONUT_DOC_DIR}/donut-tui.bash")
if(DONUT_BUILD_DOCS)
  file(MAKE_DIRECTORY "${DONUT_DOC_DIR}")
  set(DONUT_MAN_SOURCES "${CMAKE_CURRENT_SOURCE_DIR}/doc/donut-tui.1.in"
                        "${CMAKE_CURRENT_SOURCE_DIR}/doc/config.example.toml")
  # CMake 3.25 does not put the emulator before a target's name in a custom command by itself.
  set(docs_program ${CMAKE_CROSSCOMPILING_EMULATOR} $<TARGET_FILE:donut-tui-docs>)
  add_custom_command(OUTPUT "${DONUT_MAN_PAGE}"
                     COMMAND ${docs_program} man ${DONUT_MAN_SOURCES} "${DONUT_MAN_PAGE}"
                     DEPENDS donut-tui-docs ${DONUT_MAN_SOURCES} COMMENT "Writing the man page")
  add_custom_command(OUTPUT "${DONUT_COMPLETION}"
                     COMMAND ${docs_program} completion "${DONUT_COMPLETION}"
                     DEPENDS donut-tui-docs COMMENT "Writing the bash completion")
  add_custom_target(donut_docs ALL DEPENDS "${DONUT_MAN_PAGE}" "${DONUT_COMPLETION}")
endif()

set(CMAKE_CXX_CLANG_TIDY "")  # the program's sources end here

# Everything installed is one component, named: the install test installs that component, whose
# manifest is install_manifest_donut-tui.txt, so that it never overwrites the install_manifest.txt
# of the user's own `cmake --install build` (the README's uninstall reads it).
set(CMAKE_INSTALL_DEFAULT_COMPONENT_NAME donut-tui)
install(TARGETS donut-tui RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES ${DONUT_RAMP_FILES} DESTINATION ${CMAKE_INSTALL_DATADIR}/donut-tui/ramps)
if(DONUT_BUILD_DOCS)
  # The man page is written again at install time, so that its FILES section names the prefix it is
  # installed under (cmake --install --prefix), not the one configured.
  foreach(dir DATADIR MANDIR)
    if(IS_ABSOLUTE "${CMAKE_INSTALL_${dir}}")
      set(DONUT_INSTALL_${dir} "${CMAKE_INSTALL_${dir}}")
    else()
      set(DONUT_INSTALL_${dir} "\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_${dir}}")
    endif()
  endforeach()
  list(TRANSFORM DONUT_MAN_SOURCES REPLACE "^(.+)$" "\"\\1\"" OUTPUT_VARIABLE quoted_sources)
  list(JOIN quoted_sources " " quoted_sources)
  install(CODE "
    set(page \"${DONUT_DOC_DIR}/installed/donut-tui.1\")
    file(MAKE_DIRECTORY \"${DONUT_DOC_DIR}/installed\")
    execute_process(COMMAND \"$<TARGET_FILE:donut-tui-docs>\" man ${quoted_sources} \"\${page}\"
                            \"${DONUT_INSTALL_DATADIR}/donut-tui\" RESULT_VARIABLE written)
    if(NOT written EQUAL 0)
      message(FATAL_ERROR \"donut-tui-docs could not write the man page \${page}\")
    endif()
    file(INSTALL DESTINATION \"${DONUT_INSTALL_MANDIR}/man1\" TYPE FILE FILES \"\${page}\")")
  install(FILES "${DONUT_COMPLETION}" DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
          RENAME donut-tui)
endif()

if(DONUT_BUILD_TESTS)
  enable_testing()  # include(CTest) did it unless BUILD_TESTING is off
  add_subdirectory(tests)
endif()

if(DONUT_FUZZ)
  add_subdirectory(fuzz)
endif()

if(DONUT_BUILD_BENCHMARKS)
  find_package(benchmark CONFIG QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "Google Benchmark not found: benchmarks are not built")
  endif()
endif()
