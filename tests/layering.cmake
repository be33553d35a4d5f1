# build.layering: includes run down the layers only. Two ways: the include graph against the
# layers as src/CMakeLists.txt links them (tests/layering_check.py, every file), and the compiler
# itself refusing a wrong-way include (a scene file including a frame header does not build,
# while a frame file including a scene header does).
get_property(donut_layers GLOBAL PROPERTY DONUT_LAYERS)
add_library(donut_layering_down OBJECT EXCLUDE_FROM_ALL layering/frame_includes_scene.cpp)
target_link_libraries(donut_layering_down PRIVATE donut_frame)
add_library(donut_layering_up OBJECT EXCLUDE_FROM_ALL layering/scene_includes_frame.cpp)
target_link_libraries(donut_layering_up PRIVATE donut_scene)
add_test(NAME build.layering
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 "-DLAYERS=${donut_layers}" -P ${CMAKE_CURRENT_SOURCE_DIR}/layering_build_check.cmake)
# It builds in the build tree: not beside another test that does.
set_tests_properties(build.layering PROPERTIES LABELS build RESOURCE_LOCK build_tree)
