# The command line itself, the style checks, the e2e and reliability suites: none of them needs
# GoogleTest, only the unit tests do.

# No test reads the config file of whoever runs the suite: XDG_CONFIG_HOME points at an empty
# directory (a test that wants a config file sets its own). Called at the end of each directory's
# list, for the tests added there.
set(DONUT_TEST_CONFIG_HOME ${CMAKE_CURRENT_BINARY_DIR}/empty-config-home)
file(MAKE_DIRECTORY ${DONUT_TEST_CONFIG_HOME})
function(donut_isolate_config_home)
  get_property(tests_here DIRECTORY PROPERTY TESTS)
  if(tests_here)
    set_property(TEST ${tests_here} APPEND
                 PROPERTY ENVIRONMENT "XDG_CONFIG_HOME=${DONUT_TEST_CONFIG_HOME}")
  endif()
endfunction()

add_test(NAME cli.version COMMAND donut-tui --version)
set_tests_properties(cli.version PROPERTIES PASS_REGULAR_EXPRESSION "^donut-tui ${PROJECT_VERSION}\n$")
add_test(NAME cli.help COMMAND donut-tui --help)
set_tests_properties(cli.help PROPERTIES
  PASS_REGULAR_EXPRESSION "Usage: donut-tui.*--rates.*--dump.*Keys while it runs.*pause or resume")
add_test(NAME cli.list_ramps COMMAND donut-tui --list-ramps)
set_tests_properties(cli.list_ramps PROPERTIES
  PASS_REGULAR_EXPRESSION "^classic +\\.,-~:;=!\\*#\\$@ +built in\n")
# A bad value: exit status exactly 2 and one line naming the option.
add_test(NAME cli.bad_value_fails
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:donut-tui> "-DARGS=--radius nan"
          -DEXPECTED_STATUS=2 "-DERROR_REGEX=^donut-tui: --radius expects a finite number"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/exit_status_check.cmake)
# Installed elsewhere (stripped, the user's install manifest untouched) and started from another
# directory, it still finds its ramps, its man page names where it was installed, and its man
# page and bash completion work.
add_test(NAME cli.installed_copy_finds_its_ramps
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DBINDIR=${CMAKE_INSTALL_BINDIR}
          -DDATADIR=${CMAKE_INSTALL_DATADIR} -DMANDIR=${CMAKE_INSTALL_MANDIR}
          -DPYTHON=/usr/bin/python3 -DCHECKS=${CMAKE_CURRENT_SOURCE_DIR}/cli
          -DREADELF=${CMAKE_READELF} -P ${CMAKE_CURRENT_SOURCE_DIR}/install_check.cmake)
# The man page: groff without warnings, every option and key of --help in it.
add_test(NAME cli.man_page
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/man_page_check.py
          $<TARGET_FILE:donut-tui> ${DONUT_MAN_PAGE})
# The bash completion, sourced in bash: option names and the values that are names.
add_test(NAME cli.completion
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/completion_check.py
          $<TARGET_FILE:donut-tui> ${DONUT_COMPLETION})
set_tests_properties(cli.completion PROPERTIES SKIP_RETURN_CODE 77)
# A copy of the binary on its own runs (the built-in classic); bad files beside it are skipped.
add_test(NAME cli.lone_binary_and_skipped_ramps
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:donut-tui> -DSCRATCH=${PROJECT_BINARY_DIR}/lone-binary
          -DINSTALLED_DIR=${DONUT_INSTALLED_DATA_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/lone_binary_check.cmake)
set_tests_properties(cli.lone_binary_and_skipped_ramps PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED: ")
# The fault hook is in donut-tui-faults only, not in the program that gets installed.
add_test(NAME cli.no_fault_hook_in_release
  COMMAND ${CMAKE_COMMAND} -DRELEASE=$<TARGET_FILE:donut-tui>
          -DFAULTS=$<TARGET_FILE:donut-tui-faults> -P ${CMAKE_CURRENT_SOURCE_DIR}/fault_hook_check.cmake)
set_tests_properties(cli.version cli.help cli.list_ramps cli.bad_value_fails
                     cli.installed_copy_finds_its_ramps cli.lone_binary_and_skipped_ramps
                     cli.no_fault_hook_in_release cli.man_page cli.completion PROPERTIES LABELS cli)
if(NOT DONUT_BUILD_DOCS)  # no man page nor completion to test
  set_tests_properties(cli.installed_copy_finds_its_ramps cli.man_page cli.completion
                       PROPERTIES DISABLED TRUE)
endif()
# Output that cannot be written (a full disk, a closed stdout, a pipe nobody reads) is an error
# in every mode.
foreach(mode help version list-ramps dump)
  foreach(where full closed pipe)
    add_test(NAME cli.write_error.${mode}.${where}
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/write_error_check.sh $<TARGET_FILE:donut-tui>
                     ${where} --${mode})
    set_tests_properties(cli.write_error.${mode}.${where} PROPERTIES LABELS cli)
  endforeach()
endforeach()

# --model: the shipped models draw, and each kind of bad file gets its one line and exit 2.
foreach(case shipped missing empty truncated junk degenerate nan too_big too_many)
  add_test(NAME cli.model.${case}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/model_check.py
                   $<TARGET_FILE:donut-tui> ${PROJECT_SOURCE_DIR} ${case})
  set_tests_properties(cli.model.${case} PROPERTIES LABELS cli TIMEOUT 300)
endforeach()

# The C++ sources are as clang-format writes them (scripts/test installs it).
# Other major versions format differently: the check runs with the one .clang-format was
# written for (Debian 12's).
find_program(DONUT_CLANG_FORMAT clang-format)
set(clang_format_14 "")
if(DONUT_CLANG_FORMAT)
  execute_process(COMMAND ${DONUT_CLANG_FORMAT} --version OUTPUT_VARIABLE clang_format_version)
  string(REGEX MATCH "version ([0-9]+)" clang_format_version "${clang_format_version}")
  if(CMAKE_MATCH_1 STREQUAL "14")
    set(clang_format_14 "${DONUT_CLANG_FORMAT}")
  else()
    message(STATUS "clang-format ${CMAKE_MATCH_1}, not 14: no style.clang_format test")
  endif()
endif()
if(clang_format_14)
  add_test(NAME style.clang_format
    COMMAND ${CMAKE_COMMAND} -DCLANG_FORMAT=${clang_format_14} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/format_check.cmake)
  set_tests_properties(style.clang_format PROPERTIES LABELS style)
elseif(NOT DONUT_CLANG_FORMAT)
  message(STATUS "clang-format not found: no style.clang_format test (apt-get install clang-format)")
endif()

# The build itself: standard C++20 and GCC's extra warnings on every source; configuring works
# without tmux and without GoogleTest.
add_test(NAME build.strict_flags
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DCOMPILER_ID=${CMAKE_CXX_COMPILER_ID}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/flags_check.cmake)
foreach(missing tmux gtest)
  add_test(NAME build.configure_without_${missing}
    COMMAND ${CMAKE_COMMAND} -DMISSING=${missing} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DSCRATCH=${PROJECT_BINARY_DIR}/configure-without-${missing}
            -DGENERATOR=${CMAKE_GENERATOR} -DCXX=${CMAKE_CXX_COMPILER}
            -DCLANG_FORMAT=${clang_format_14}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/configure_check.cmake)
endforeach()
set_tests_properties(build.strict_flags build.configure_without_tmux build.configure_without_gtest
                     PROPERTIES LABELS build)

# The e2e and reliability tests drive the program in tmux; without it, the ones that need it
# report themselves skipped (exit 77), and the ones on a bare pty still run.
find_program(DONUT_TMUX tmux)
if(NOT DONUT_TMUX)
  message(STATUS "tmux not found (Debian: tmux): the e2e and reliability tests that need it "
                 "will be skipped; scripts/test installs it")
endif()
set(DONUT_SKIPPED 77)

# The config file: in tmux (interactive, no_color, bad_file) and through --print-config.
foreach(case interactive no_color bad_file print_config print_config_over_itself
            ramp_next_to_it)
  add_test(NAME cli.config.${case}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/config_e2e.py
                   $<TARGET_FILE:donut-tui> ${case})
  set_tests_properties(cli.config.${case} PROPERTIES LABELS cli TIMEOUT 300 SKIP_RETURN_CODE 77
                       ENVIRONMENT "DONUT_E2E_TMUX=${DONUT_TMUX}")
endforeach()

# The picture as a person sees it: xterm with DejaVu Sans Mono on Xvfb (scripts/screenshots), no
# dark seams at the cells' edges in the block modes, in colour and without (the dither). Skipped
# without Xvfb and xterm.
foreach(mode half quadrant sextant)
  add_test(NAME screenshot.seams.${mode}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/screenshot/seams_check.py
                   ${PROJECT_SOURCE_DIR}/scripts/screenshots $<TARGET_FILE:donut-tui> ${mode})
  add_test(NAME screenshot.seams.${mode}.monochrome
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/screenshot/seams_check.py
                   ${PROJECT_SOURCE_DIR}/scripts/screenshots $<TARGET_FILE:donut-tui> ${mode} off)
  set_tests_properties(screenshot.seams.${mode} screenshot.seams.${mode}.monochrome PROPERTIES
                       LABELS screenshot TIMEOUT 600 SKIP_RETURN_CODE 77 RESOURCE_LOCK xvfb)
endforeach()

# Braille in colour reads as bright as half blocks (the mean of the donut's cells, within 15%).
add_test(NAME screenshot.braille_brightness
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/screenshot/brightness_check.py
                 ${PROJECT_SOURCE_DIR}/scripts/screenshots $<TARGET_FILE:donut-tui>)
set_tests_properties(screenshot.braille_brightness PROPERTIES LABELS screenshot TIMEOUT 600
                     SKIP_RETURN_CODE 77 RESOURCE_LOCK xvfb)

# End-to-end tests: the real program in tmux and through a pty.
add_subdirectory(e2e)

# Reliability: exit paths, hostile environments, bad input, soak (see tests/reliability/).
add_subdirectory(reliability)

find_package(GTest QUIET)
if(NOT GTest_FOUND)
  message(STATUS "GoogleTest not found (Debian: libgtest-dev): the unit tests are not built; "
                 "scripts/test installs it")
  return()
endif()
include(GoogleTest)

add_executable(donut_unit_tests
  unit/asciicast_test.cpp
  unit/blue_noise_test.cpp
  unit/composers_test.cpp
  unit/controller_test.cpp
  unit/digest_test.cpp
  unit/frame_test.cpp
  unit/input_test.cpp
  unit/keys_test.cpp
  unit/mesh_render_test.cpp
  unit/mesh_test.cpp
  unit/model_test.cpp
  unit/modes_test.cpp
  unit/options_test.cpp
  unit/looks_test.cpp
  unit/palette_test.cpp
  unit/png_test.cpp
  unit/ramp_search_test.cpp
  unit/ramp_test.cpp
  unit/render_test.cpp
  unit/shadow_test.cpp
  unit/rotation_test.cpp
  unit/screen_plan_test.cpp
  unit/snapshot_test.cpp
  unit/status_line_test.cpp
  unit/surfaces_test.cpp
  unit/terminal_size_test.cpp
  unit/tone_test.cpp
  unit/torus_test.cpp
  unit/tube_pixels_test.cpp
  unit/tubes_test.cpp
  unit/tour_test.cpp
  unit/write_all_test.cpp)
find_package(PNG REQUIRED)  # png_test reads the snapshots' PNGs back
target_link_libraries(donut_unit_tests PRIVATE donut_core GTest::gtest_main nlohmann_json::nlohmann_json
                                               PNG::PNG)
if(DONUT_BUILD_DOCS)
  target_sources(donut_unit_tests PRIVATE unit/docs_test.cpp)
  add_dependencies(donut_unit_tests donut_docs)  # docs_test reads the man page
endif()
target_compile_definitions(donut_unit_tests PRIVATE
  DONUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" DONUT_BUILD_DIR="${PROJECT_BINARY_DIR}")
gtest_discover_tests(donut_unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# The block and braille glyphs against their Unicode names (Python's unicodedata).
add_executable(donut_glyph_table unit/glyph_table.cpp)
target_link_libraries(donut_glyph_table PRIVATE donut_core)
add_test(NAME unit.glyph_names
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/unit/glyph_names.py
                 ${CMAKE_CROSSCOMPILING_EMULATOR} $<TARGET_FILE:donut_glyph_table>)
set_tests_properties(unit.glyph_names PROPERTIES LABELS unit)

# No allocation per frame in steady state: its own executable, since it replaces the global
# operator new and delete.
add_executable(donut_alloc_tests alloc/no_allocation_test.cpp)
target_link_libraries(donut_alloc_tests PRIVATE donut_core GTest::gtest_main)
target_compile_definitions(donut_alloc_tests PRIVATE DONUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(donut_alloc_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

donut_isolate_config_home()

include(layering.cmake)
