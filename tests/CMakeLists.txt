find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(donut_unit_tests
  unit/frame_test.cpp
  unit/keys_test.cpp
  unit/model_test.cpp
  unit/options_test.cpp
  unit/ramp_test.cpp
  unit/render_test.cpp
  unit/rotation_test.cpp
  unit/torus_test.cpp)
target_link_libraries(donut_unit_tests PRIVATE donut_core GTest::gtest_main)
target_compile_definitions(donut_unit_tests PRIVATE
  DONUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" DONUT_BUILD_DIR="${PROJECT_BINARY_DIR}")
gtest_discover_tests(donut_unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# End-to-end tests: the real program in tmux and through a pty.
add_subdirectory(e2e)

# Reliability: exit paths, hostile environments, bad input, soak (see tests/reliability/).
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/reliability/CMakeLists.txt")
  add_subdirectory(reliability)
endif()
