# Reliability tests (owned by tests/reliability/*.py): every exit path, resize storms, hostile
# environments, bad input, valgrind. One CTest entry per case; each runs the real donut-tui in
# a private tmux server or on a bare pty and takes a few seconds on an idle machine; it waits for
# what it expects until a generous deadline (the harness's PATIENCE, 30 s), never against a
# wall-clock limit, and the TIMEOUT ends only a case that hangs. Run them with
#   ctest --test-dir <build> -L reliability --output-on-failure -j2
# The soak runs (minutes long) are not registered unless -DDONUT_SOAK_TESTS=ON; then they carry
# the label "soak", so `ctest -LE soak` leaves them out and `ctest -L soak` runs only them.
# Sanitizers: scripts/test-sanitize. Fuzzing: fuzz/run.

# Most cases need tmux (DONUT_TMUX, found in tests/CMakeLists.txt): without it they report
# themselves skipped. The injected faults need donut-tui-faults (the exit cases get its path).
find_program(DONUT_REL_VALGRIND valgrind)
# Debian's python3, the one with python3-pexpect and python3-pyte (a pyenv python may come first
# on PATH without them). Only the standard library is needed here.
set(DONUT_REL_PYTHON /usr/bin/python3 CACHE FILEPATH "Python 3 for the reliability tests")
option(DONUT_SOAK_TESTS "Register the soak runs (minutes each) with CTest, label soak" OFF)

set(DONUT_REL_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

# donut_reliability_tests(<group> <script> <case>...): reliability.<group>.<case> for each case.
function(donut_reliability_tests group script)
  foreach(case IN LISTS ARGN)
    add_test(NAME reliability.${group}.${case}
             COMMAND ${DONUT_REL_PYTHON} ${DONUT_REL_DIR}/${script} $<TARGET_FILE:donut-tui>
                     ${case})
    set_tests_properties(reliability.${group}.${case} PROPERTIES
                         TIMEOUT 300 LABELS reliability SKIP_RETURN_CODE ${DONUT_SKIPPED}
                         ENVIRONMENT "DONUT_REL_TMUX=${DONUT_TMUX}")
  endforeach()
endfunction()

# 1. Exit paths: keys, signals from outside, faults injected with DONUT_TUI_FAULT into
# donut-tui-faults (and donut-tui ignoring that variable).
set(DONUT_REL_EXIT_CASES
  q esc q_paused shift_q esc_esc esc_esc_help ctrl_c ctrl_backslash
  sigint sigterm sighup sigquit sigterm_paused sighup_paused sigterm_help
  exception fault_segv fault_abort fault_fpe fault_bus release_ignores_fault
  kill_segv kill_abort kill_fpe kill_bus kill_ill kill_segv_paused
  crash_padding crash_long_rmcup crash_mouse frame_log_write_error
  q_no_mouse q_dragging screensaver_key screensaver_click screensaver_sigterm screensaver_segv
  q_recording sigterm_recording fault_segv_recording record_write_error
  sigusr1 sigusr2 sigalrm sigvtalrm sigxcpu sigsys sigpipe sigxfsz)
donut_reliability_tests(exit exit_paths.py ${DONUT_REL_EXIT_CASES})
foreach(case IN LISTS DONUT_REL_EXIT_CASES)
  set_property(TEST reliability.exit.${case} APPEND PROPERTY ENVIRONMENT
               "DONUT_REL_FAULT_BINARY=$<TARGET_FILE:donut-tui-faults>")
endforeach()

# 1b. Terminal output and recording: a terminal left O_NONBLOCK and stalled, a file size limit,
# what a recording carries, an existing --record file, a crash's last recorded event.
set(DONUT_REL_OUTPUT_CASES nonblocking_stall nonblocking_stall_recording nonblocking_suspend
    file_limit_screen recording_modes record_keeps_file crash_recording crash_before_frame
    drain_takes_crash_signals dump_nonblocking synchronized_updates)
donut_reliability_tests(output terminal_output.py ${DONUT_REL_OUTPUT_CASES})
foreach(case IN LISTS DONUT_REL_OUTPUT_CASES)
  set_property(TEST reliability.output.${case} APPEND PROPERTY ENVIRONMENT
               "DONUT_REL_FAULT_BINARY=$<TARGET_FILE:donut-tui-faults>")
endforeach()

# 2. Resize storms and tiny sizes.
donut_reliability_tests(resize resize_storm.py
  burst paced paused_burst tiny start_tiny help_storm)

# 3. Terminals, locales, ESCDELAY.
donut_reliability_tests(env environment.py
  term_unset term_empty term_dumb term_unknown term_nocup term_hardcopy term_too_long
  stdin_not_tty stdout_not_tty stdin_stdout_not_tty
  lc_all_c lang_c other_category_unknown unicode_ramp_in_c wide_glyph_ramp
  escdelay_default escdelay_user escdelay_bad record_small_file_limit open_files_limit other_terms
  stale_size_variables locale_not_installed unicode_from_config terminal_one_way)

# The cases that load the machine (resize storms) and the ones that time Esc against ESCDELAY
# do not run beside each other, nor beside the e2e suite's (tests/e2e/CMakeLists.txt).
set_tests_properties(reliability.resize.burst reliability.resize.paced
                     reliability.resize.paused_burst reliability.resize.help_storm
                     reliability.env.escdelay_default reliability.env.escdelay_user
                     PROPERTIES RESOURCE_LOCK donut_machine)

# 3a. Terminals of any claimed size (a bare pty): peak memory, out of memory at the start and on
# a resize, the scroll region, the alternate screen entered once.
donut_reliability_tests(size screen_size.py
  huge_start huge_resize memory_limit_start memory_limit_resize no_size_scroll_region
  crash_scroll_region crash_after_resize alternate_screen_once colour_frame_one_write
  sync_when_asked)

# 3b. The first key pressed, before curses has put the terminal in keypad transmit mode.
donut_reliability_tests(first_key first_keys.py
  up down left right right_xterm shift_tab f1 tab space
  x10_then_tab osc_then_up focus_then_f1 dcs_then_shift_tab)

# 4. Bad command lines and ramp files, table-driven.
donut_reliability_tests(bad_input bad_input.py
  options combinations echoed_values empty_names frame_log_files record_files config_files
  allocation ramp_files
  accepted)

# 7. valgrind on headless and interactive runs.
if(DONUT_REL_VALGRIND AND NOT DONUT_SANITIZE)
  donut_reliability_tests(valgrind valgrind_runs.py dump benchmark interactive one_column)
  foreach(case dump benchmark interactive one_column)
    set_property(TEST reliability.valgrind.${case} APPEND PROPERTY ENVIRONMENT
                 "DONUT_REL_VALGRIND=${DONUT_REL_VALGRIND}")
    set_property(TEST reliability.valgrind.${case} PROPERTY RESOURCE_LOCK donut_machine)
  endforeach()
else()
  message(STATUS "valgrind not found (or a sanitizer build): no reliability.valgrind tests")
endif()

# 8. Soak: a million headless frames, thousands of random keys and resizes (minutes each).
if(DONUT_SOAK_TESTS)
  add_test(NAME soak.headless
           COMMAND ${DONUT_REL_PYTHON} ${DONUT_REL_DIR}/soak/soak.py $<TARGET_FILE:donut-tui>
                   headless)
  add_test(NAME soak.interactive
           COMMAND ${DONUT_REL_PYTHON} ${DONUT_REL_DIR}/soak/soak.py $<TARGET_FILE:donut-tui>
                   interactive)
  set_tests_properties(soak.headless soak.interactive PROPERTIES
                       TIMEOUT 1800 LABELS soak RUN_SERIAL TRUE SKIP_RETURN_CODE ${DONUT_SKIPPED}
                       ENVIRONMENT "DONUT_REL_TMUX=${DONUT_TMUX}")
endif()

donut_isolate_config_home()
