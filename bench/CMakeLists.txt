# Frame compute benchmarks (Google Benchmark), the baselines they are compared with and the
# programs bench/run times against donut-tui. bench/run builds and runs everything and prints the
# table; see doc/performance.md.
enable_language(C)

# donut.c's two published algorithms (donut_c.h), compiled as published: C at -O2 (after the
# build type's flags, so it wins), the default target, no fast-math.
add_library(donut_c STATIC donut_c_2006.c donut_c_2021.c)
target_include_directories(donut_c PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(donut_c PRIVATE c_std_11)
target_compile_options(donut_c PRIVATE -O2 -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                       -Wdouble-promotion)
target_link_libraries(donut_c PUBLIC m)
foreach(year 2006 2021)
  add_executable(donut_c_${year} donut_c_main.c)
  target_compile_definitions(donut_c_${year} PRIVATE DONUT_C_YEAR=${year})
  target_compile_options(donut_c_${year} PRIVATE -O2 -Wall -Wextra -Wpedantic -Wconversion)
  target_link_libraries(donut_c_${year} PRIVATE donut_c)
endforeach()

# The seed's method as a whole process, for the same pairs.
add_executable(donut_seed_baseline seed_baseline_main.cpp baseline_renderer.cpp)
target_link_libraries(donut_seed_baseline PRIVATE donut_core)

# The simplest correct ncurses program drawing the same donut (measure_terminal.py).
add_executable(donut_naive_curses naive_curses.cpp baseline_renderer.cpp)
target_link_libraries(donut_naive_curses PRIVATE donut_core donut_ncursesw)

# What waiting on a terminal and writing a frame's bytes costs any program (measure_terminal.py).
add_executable(donut_terminal_floor terminal_floor.c)
target_compile_options(donut_terminal_floor PRIVATE -O2 -Wall -Wextra -Wpedantic -Wconversion)

# The mesh budgets (issue 19): a frame of 100k triangles, reading 1M, the memory that takes.
add_executable(donut_mesh_bench mesh_bench.cpp)
target_link_libraries(donut_mesh_bench PRIVATE donut_core)

add_executable(donut_frame_bench frame_bench.cpp baseline_renderer.cpp)
target_link_libraries(donut_frame_bench PRIVATE donut_core donut_c benchmark::benchmark)

# The two donut.c programs draw donut.c's frames, and nearly the same ones (bench/run reports it).
add_executable(donut_c_agreement donut_c_agreement.c)
target_compile_options(donut_c_agreement PRIVATE -Wall -Wextra -Wpedantic -Wconversion)
target_link_libraries(donut_c_agreement PRIVATE donut_c)

if(DONUT_BUILD_TESTS)
  # The baseline must draw the fast path's picture, or the ratio compares different work.
  add_test(NAME bench.baseline_agrees COMMAND donut_frame_bench --check-only)
  set_tests_properties(bench.baseline_agrees PROPERTIES LABELS unit TIMEOUT 120)
  add_test(NAME bench.donut_c_agreement COMMAND donut_c_agreement)
  set_tests_properties(bench.donut_c_agreement PROPERTIES LABELS unit TIMEOUT 120)
  # The programs bench/run times as whole processes run from the build tree.
  add_test(NAME bench.programs_run COMMAND donut_seed_baseline 3 80x22 314x90)
  set_tests_properties(bench.programs_run PROPERTIES LABELS unit TIMEOUT 60
                       PASS_REGULAR_EXPRESSION "^seed baseline: 80x22, 314x90 samples, 3 frames")
endif()
