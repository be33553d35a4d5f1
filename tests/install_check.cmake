# Installs the build into a scratch prefix, as the README does (--strip), then runs what got
# installed from another directory: the binary must list the installed ramps and dump a frame and
# have no symbol table left, `man -l` must show the installed man page, whose FILES section names
# the prefix installed to, and the installed man page and bash completion must pass the checks the
# build's pass (tests/cli/man_page_check.py, completion_check.py) against the installed binary.
# The user's own install_manifest.txt (the README's uninstall reads it) is left as it was: the
# test installs the component donut-tui, whose manifest is another file.
# Takes BUILD_DIR, BINDIR, DATADIR, MANDIR (GNUInstallDirs' relative paths), PYTHON, CHECKS,
# READELF.
set(prefix "${BUILD_DIR}/install-check")
file(REMOVE_RECURSE "${prefix}")
set(manifest "${BUILD_DIR}/install_manifest.txt")
function(manifest_state out)
  if(EXISTS "${manifest}")
    file(SHA256 "${manifest}" digest)
    set(${out} "${digest}" PARENT_SCOPE)
  else()
    set(${out} "absent" PARENT_SCOPE)
  endif()
endfunction()
manifest_state(manifest_before)
execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}"
                        --component donut-tui --strip
                RESULT_VARIABLE installed OUTPUT_QUIET)
manifest_state(manifest_after)
file(REMOVE "${BUILD_DIR}/install_manifest_donut-tui.txt")
if(NOT installed EQUAL 0)
  message(FATAL_ERROR "cmake --install failed")
endif()
if(NOT manifest_after STREQUAL manifest_before)
  message(FATAL_ERROR "the test's install changed ${manifest} (${manifest_before} before, "
                      "${manifest_after} after): the README's uninstall would remove the wrong "
                      "files")
endif()
set(program "${prefix}/${BINDIR}/donut-tui")
set(man_page "${prefix}/${MANDIR}/man1/donut-tui.1")
set(completion "${prefix}/${DATADIR}/bash-completion/completions/donut-tui")
foreach(file IN ITEMS "${program}" "${man_page}" "${completion}")
  if(NOT EXISTS "${file}")
    message(FATAL_ERROR "cmake --install did not install ${file}")
  endif()
endforeach()

# --strip: no symbol table in the installed binary.
if(READELF)
  execute_process(COMMAND "${READELF}" -S "${program}" RESULT_VARIABLE read
                  OUTPUT_VARIABLE sections)
  if(NOT read EQUAL 0 OR sections MATCHES "\\.symtab")
    message(FATAL_ERROR "the installed ${program} is not stripped (readelf -S exit ${read})")
  endif()
else()
  message(STATUS "readelf not found (Debian: binutils): not checked that --strip stripped")
endif()
# The man page names the prefix installed to, not the one configured (roff escapes its dashes,
# and may break the line after each slash: \:).
file(READ "${man_page}" page_source)
string(REPLACE "-" "\\-" installed_data "${prefix}/${DATADIR}/donut-tui")
string(REPLACE "/" "/\\:" installed_data "${installed_data}")
set(installed_ramps "${installed_data}/ramps/*.ramp")
string(FIND "${page_source}" ".I ${installed_ramps}\n" at)
if(at EQUAL -1)
  message(FATAL_ERROR "the installed man page's FILES do not name ${installed_ramps}")
endif()

execute_process(COMMAND "${program}" --list-ramps WORKING_DIRECTORY /
                RESULT_VARIABLE listed OUTPUT_VARIABLE listing ERROR_VARIABLE errors)
if(NOT listed EQUAL 0 OR NOT listing MATCHES "${prefix}/${DATADIR}/donut-tui/ramps/smooth.ramp")
  message(FATAL_ERROR "installed donut-tui did not find its ramps: ${listing}${errors}")
endif()
execute_process(COMMAND "${program}" --dump --size 40x12 WORKING_DIRECTORY /
                RESULT_VARIABLE dumped OUTPUT_VARIABLE frame)
string(REGEX MATCHALL "\n" lines "${frame}")
list(LENGTH lines count)
if(NOT dumped EQUAL 0 OR NOT count EQUAL 12)
  message(FATAL_ERROR "installed donut-tui --dump gave ${count} lines")
endif()

# man -l reads the installed page as a user would; MANWIDTH keeps its lines whole enough to match.
find_program(MAN man)
if(MAN)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env MANWIDTH=200 MANPAGER=cat "${MAN}" -l "${man_page}"
                  WORKING_DIRECTORY / RESULT_VARIABLE shown OUTPUT_VARIABLE page ERROR_VARIABLE errors)
  if(NOT shown EQUAL 0 OR NOT page MATCHES "donut-tui - a lit, spinning ASCII torus"
     OR NOT page MATCHES "CONFIG FILE")
    message(FATAL_ERROR "man -l ${man_page} (exit ${shown}): ${errors}${page}")
  endif()
else()
  message(STATUS "man not found (Debian: man-db): the installed page is checked with groff only")
endif()
execute_process(COMMAND "${PYTHON}" "${CHECKS}/man_page_check.py" "${program}" "${man_page}"
                WORKING_DIRECTORY / RESULT_VARIABLE checked OUTPUT_VARIABLE out ERROR_VARIABLE errors)
if(NOT checked EQUAL 0)
  message(FATAL_ERROR "the installed man page: ${out}${errors}")
endif()
execute_process(COMMAND "${PYTHON}" "${CHECKS}/completion_check.py" "${program}" "${completion}"
                WORKING_DIRECTORY / RESULT_VARIABLE checked OUTPUT_VARIABLE out ERROR_VARIABLE errors)
if(checked EQUAL 77)
  message(STATUS "bash-completion not installed: the installed completion is not checked")
elseif(NOT checked EQUAL 0)
  message(FATAL_ERROR "the installed bash completion: ${out}${errors}")
endif()
file(REMOVE_RECURSE "${prefix}")
