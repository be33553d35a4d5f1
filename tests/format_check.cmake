# Fails when a C++ file of the tree is not as clang-format (with the tree's .clang-format) would
# write it, and names the files. Fix with: clang-format -i <files>.
file(GLOB_RECURSE sources LIST_DIRECTORIES false
     "${SOURCE_DIR}/src/*.cpp" "${SOURCE_DIR}/src/*.hpp" "${SOURCE_DIR}/include/*.hpp"
     "${SOURCE_DIR}/tests/*.cpp" "${SOURCE_DIR}/tests/*.hpp" "${SOURCE_DIR}/bench/*.cpp"
     "${SOURCE_DIR}/bench/*.hpp" "${SOURCE_DIR}/fuzz/*.cpp" "${SOURCE_DIR}/fuzz/*.hpp")
set(unformatted "")
foreach(source IN LISTS sources)
  execute_process(COMMAND "${CLANG_FORMAT}" --dry-run -Werror "${source}"
                  RESULT_VARIABLE result OUTPUT_QUIET ERROR_VARIABLE differences)
  if(NOT result EQUAL 0)
    file(RELATIVE_PATH name "${SOURCE_DIR}" "${source}")
    string(APPEND unformatted " ${name}")
    message("${differences}")
  endif()
endforeach()
list(LENGTH sources count)
if(unformatted)
  message(FATAL_ERROR "not clang-formatted:${unformatted}; run clang-format -i on them")
endif()
message(STATUS "${count} files formatted as .clang-format says")
