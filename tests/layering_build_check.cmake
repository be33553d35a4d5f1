# cmake -DSOURCE_DIR=... -DBUILD_DIR=... -DLAYERS=name=dep,dep;... -P layering_build_check.cmake
find_package(Python3 REQUIRED COMPONENTS Interpreter)
execute_process(COMMAND ${Python3_EXECUTABLE} ${SOURCE_DIR}/tests/layering_check.py ${SOURCE_DIR}
                        ${LAYERS}
                RESULT_VARIABLE graph OUTPUT_VARIABLE out ERROR_VARIABLE out)
message("${out}")
if(NOT graph EQUAL 0)
  message(FATAL_ERROR "an include runs the wrong way (above)")
endif()

# The right way builds: the probes' set-up is sound.
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BUILD_DIR} --target donut_layering_down
                RESULT_VARIABLE down OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT down EQUAL 0)
  message(FATAL_ERROR "frame including a scene header did not build:\n${out}")
endif()
# The wrong way does not, and for the include: the frame header is not on the scene's path.
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BUILD_DIR} --target donut_layering_up
                RESULT_VARIABLE up OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(up EQUAL 0)
  message(FATAL_ERROR "scene including a frame header built: the layers' include paths do not "
                      "keep the layers apart")
endif()
if(NOT out MATCHES "donut/frame/cell_frame\\.hpp: No such file")
  message(FATAL_ERROR "scene including a frame header failed, but not for the include:\n${out}")
endif()
message("scene cannot include a frame header; frame can include a scene header")
