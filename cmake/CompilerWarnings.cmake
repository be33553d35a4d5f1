# Warnings for every target that links the given INTERFACE target.
function(donut_set_warnings target)
  target_compile_options(${target} INTERFACE
    -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion -Wnon-virtual-dtor
    -Wold-style-cast -Wcast-align -Wunused -Woverloaded-virtual -Wnull-dereference
    -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough -Wundef -Wmissing-declarations)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} INTERFACE
      -Wduplicated-cond -Wduplicated-branches -Wlogical-op -Wuseless-cast)
  elseif(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    # GCC's -Wmissing-declarations (a function with external linkage and no declaration before
    # it: one for a header or an anonymous namespace) is clang's -Wmissing-prototypes.
    target_compile_options(${target} INTERFACE -Wmissing-prototypes)
  endif()
  if(DONUT_WARNINGS_AS_ERRORS)
    target_compile_options(${target} INTERFACE -Werror)
    # GCC 12 warns about its own std::string operator+ when inlined at -O2 (GCC bug 105329):
    # shown, but not an error.
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
      target_compile_options(${target} INTERFACE -Wno-error=restrict)
    endif()
  endif()
endfunction()
