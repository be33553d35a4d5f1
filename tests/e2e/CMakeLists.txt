# End-to-end tests (owned by tests/e2e/*.py): the real donut-tui in a private tmux server or a
# pty, one CTest entry per scenario of donut_e2e.py. Run them with
#   ctest --test-dir <build> -L e2e --output-on-failure -j2
# They need Debian's python3 with python3-pexpect and python3-pyte, and most of them tmux
# (DONUT_TMUX, found in tests/CMakeLists.txt): without it those report themselves skipped.

# Debian's python3: the one with python3-pexpect and python3-pyte (a pyenv python may come first
# on PATH without them).
set(DONUT_E2E_PYTHON /usr/bin/python3 CACHE FILEPATH "Python 3 with pexpect and pyte, for e2e tests")

set(DONUT_E2E_SCENARIOS
  launch                 # 1. the donut appears, large, with a margin and a status line
  spins                  # 2. the picture moves
  pause                  # 3. space pauses and resumes
  step                   # 4. '.' steps one frame while paused
  tab_ramps              # 5. Tab / Shift-Tab over the ramps that ship
  tab_ramp_file          # 5b. the same with a second ramp from --ramp FILE
  skipped_ramps          # 5c. bad files in the ramp directory skipped, Tab over the rest
  help                   # 6. '?' help box; Esc closes it first, then quits
  escape_then_key        # 6b. Esc and another key in one read: both count
  hud                    # 7. 'i' and --no-hud
  resize                 # 8. too small, large again, q while too small
  resize_storm           # 8b. 30 random sizes, then 100x30
  quit_q                 # 9. every way out restores the terminal
  quit_esc
  quit_ctrl_c
  quit_sigterm
  hangup                 # 9b. the terminal goes away: the program must end
  suspend                # 10. Ctrl-Z, fg (also after a resize while stopped), q
  keys                   # 11. the keys reach their actions
  look_key               # 11a. v / V wear the looks; the status line names the one worn
  colour                 # 11b. 'c' and --colour, in 256 and 8 colours
  screen_matches_dump    # 11b3. only changed cells written, nothing stale: help, m, c, Ctrl-L
  modes                  # 11b2. m / M and --mode, each mode's glyphs; 24-bit under COLORTERM
  direct_colour_missing  # 11b4. COLORTERM=truecolor without a -direct entry: 256, and it says so
  idle_after_key         # 11c. paused, a changed setting shows 3 s, then the program sleeps
  resume_after_key       # 11d. paused, a featured setting, then space: resumes at once
  low_fps_keys           # 11e. at --fps 1 keys and resizes are drawn at once
  still_sleeps           # 11f. every rate 0: no frames until a key
  tall_terminal          # 11g. taller than 1000 rows: drawn in the top 1000, the rest blank
  refuse_stdin_not_tty   # 12. refusing to start, cleanly
  refuse_stdout_not_tty
  refuse_term_dumb
  refuse_term_unset
  refuse_term_unknown
  pyte_grid              # 13. the exact grid through pexpect + pyte
  status_places          # 14. status line: PAUSED stands out, fields keep their places
  help_pages             # 15. the help in pages where it does not fit
  locale_numbers         # 16. numbers with a dot under de_DE (skipped without the locale)
  benchmark_progress     # 17. a long --benchmark says how far it is, on a terminal only
  benchmark_interrupted  # 17b. Ctrl-C or SIGTERM wipes that line and ends by the signal
  mouse                  # 18. drag turns, the wheel steps R, mouse reporting on and off again
  no_mouse               # 18b. --no-mouse: no reporting, and reports do nothing
  terminal_replies       # 18c. replies and reports are no keys, mouse on or off
  split_report           # 18d. a mouse report split by a long pause: its tail is no keys
  screensaver            # 19. -s: no status line; replies and a resize do not end it, a key does
  screensaver_quits      # 19b. Esc, an arrow, F5, Alt+x, clicks and the wheel end it with 0
  record                 # 20. --record: asciicast v2, valid when killed, replays to the same screen
  record_bytes           # 20b. the recording holds exactly the bytes the terminal got
  snapshot               # 21. S: the frame as --dump writes it, .ans in colour, errors said
  snapshot_answers       # 21b. S too small says so; in 8 colours the snapshot is still --dump's
  burst_snapshot         # 21c. m S, c S, Tab S in one write: the snapshot of the new setting
  paste                  # 22. a bracketed paste is no keys: 2500 S save nothing, q does not quit
  small_answers          # 23. ? too small, m and Tab without UTF-8 say why; 0 says still
  speed_digits           # 24. 1 to 9 set the speed; --speed shows it; --speed bad is one line
  tour                   # 25. --tour 3 moves on to the tour's next stops
  model_shape            # 26. --model is one more shape of n / N; a still change of shape ends
)

# A scenario waits for what it expects until a generous deadline (the harness's PATIENCE, 30 s),
# never against a wall-clock limit; the TIMEOUT leaves room for several such waits on a loaded
# machine, and ends only a scenario that hangs.
foreach(scenario IN LISTS DONUT_E2E_SCENARIOS)
  add_test(NAME e2e.${scenario}
           COMMAND ${DONUT_E2E_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/donut_e2e.py
                   $<TARGET_FILE:donut-tui> ${scenario})
  set_tests_properties(e2e.${scenario} PROPERTIES TIMEOUT 300 LABELS e2e
                       ENVIRONMENT "DONUT_E2E_TMUX=${DONUT_TMUX}"
                       SKIP_RETURN_CODE ${DONUT_SKIPPED})
endforeach()
set_tests_properties(e2e.locale_numbers PROPERTIES SKIP_RETURN_CODE 77)
# The scenarios that load the machine (1000x1000 benchmarks, resize storms) and the ones that
# compare the program's own frame times with its 3 s or its 1 fps do not run beside each other:
# one lock for them here and in tests/reliability/.
set_tests_properties(e2e.benchmark_progress e2e.benchmark_interrupted e2e.resize_storm
                     e2e.resume_after_key e2e.low_fps_keys e2e.idle_after_key e2e.still_sleeps
                     PROPERTIES RESOURCE_LOCK donut_machine)

donut_isolate_config_home()
