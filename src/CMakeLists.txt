# The layers, lowest first. Each is a static library in its own folder, src/<layer>/, with its
# headers in include/donut/<layer>/, linked to the layers below it that it uses (FTXUI builds
# screen, dom and component so). A layer's include path holds its own headers and those of the
# layers it links, nothing else: build/layers/<layer>/include/donut/<layer> is a link to
# include/donut/<layer>, and include/ itself is on no layer's path. So a header of a layer above
# or beside is not found, and an include that runs the wrong way does not compile
# (build.layering shows it).
#
#   text  math  colour      UTF-8, quoting, locale | vectors, rotation | palettes, SGR
#   surface                 the torus and its pristine cloud
#   scene                   camera, light, sampling, what a mode means for sampling, the model
#   render                  raster, rasterizer
#   files                   output and text files, the asciicast writer
#   ramps                   luminance ramps and where ramp files are found
#   frame                   cells, composers, the ANSI frame, snapshots, the frame renderer
#   input                   the event decoder, the actions and the key table
#   ui                      the status line, the frame-rate meter, the keys' answers, the frame log
#   options                 the option table, the command line, the config file
#   app                     the --dump and --benchmark runs
#   view                    curses only: the session, signals, drawing, the interactive loop

# donut_layer(NAME DEPENDS <layers below> SOURCES <files>): the library donut_NAME.
function(donut_layer name)
  cmake_parse_arguments(PARSE_ARGV 1 layer "" "" "DEPENDS;SOURCES")
  set(root "${CMAKE_BINARY_DIR}/layers/${name}/include")
  file(MAKE_DIRECTORY "${root}/donut")
  file(CREATE_LINK "${PROJECT_SOURCE_DIR}/include/donut/${name}" "${root}/donut/${name}" SYMBOLIC)
  add_library(donut_${name} STATIC ${layer_SOURCES})
  target_include_directories(donut_${name} PUBLIC "${root}")
  list(TRANSFORM layer_DEPENDS PREPEND donut_ OUTPUT_VARIABLE below)
  target_link_libraries(donut_${name} PUBLIC donut_project_options ${below})
  # For build.layering (tests/layering_check.py): the layers as linked, NAME=DEP,DEP.
  list(JOIN layer_DEPENDS "," deps)
  set_property(GLOBAL APPEND PROPERTY DONUT_LAYERS "${name}=${deps}")
  if(NOT name STREQUAL "view")
    # For fuzz/: the curses-free sources, compiled again there with the fuzzer's flags.
    list(TRANSFORM layer_SOURCES PREPEND "${CMAKE_CURRENT_SOURCE_DIR}/"
         OUTPUT_VARIABLE sources)
    set_property(GLOBAL APPEND PROPERTY DONUT_CORE_SOURCES ${sources})
  endif()
endfunction()

foreach(layer text math colour surface scene render files ramps frame input ui options app view)
  add_subdirectory(${layer})
endforeach()

# Every layer but the view, for the tests, the benchmarks and donut-tui-docs (no curses in it).
add_library(donut_core INTERFACE)
target_link_libraries(donut_core INTERFACE donut_text donut_math donut_colour donut_surface
                                           donut_scene donut_render donut_files donut_ramps
                                           donut_frame donut_input donut_ui donut_options
                                           donut_app)
target_include_directories(donut_core INTERFACE "${DONUT_GENERATED_DIR}")
