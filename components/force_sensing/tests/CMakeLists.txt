add_executable(force_sensing_tests test_compensation.cpp test_input_gate.cpp)
# phri_sim only stands in for the sensor here: the library never sees the simulator's parameters.
target_link_libraries(force_sensing_tests PRIVATE phri_force_sensing phri_sim GTest::gtest_main)
target_compile_definitions(force_sensing_tests PRIVATE PHRI_SOURCE_DIR="${PHRI_SOURCE_DIR}")
phri_target_warnings(force_sensing_tests)
gtest_discover_tests(force_sensing_tests PROPERTIES LABELS unit)
