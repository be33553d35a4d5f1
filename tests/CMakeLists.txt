find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(donut_unit_tests
  unit/angles_test.cpp)
target_link_libraries(donut_unit_tests PRIVATE donut_core GTest::gtest_main)
target_compile_definitions(donut_unit_tests PRIVATE
  DONUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" DONUT_BUILD_DIR="${PROJECT_BINARY_DIR}")
gtest_discover_tests(donut_unit_tests DISCOVERY_TIMEOUT 60)
