# The seeded config fuzzer (label unit): every shipped config, robot, scenario and system file,
# mutated; each load is accepted or rejected with the file and line.
add_executable(config_fuzz_tests test_config_fuzz.cpp ${PHRI_SOURCE_DIR}/components/cli/src/launch.cpp)
target_include_directories(config_fuzz_tests PRIVATE ${PHRI_SOURCE_DIR}/components/cli/src)
target_link_libraries(config_fuzz_tests PRIVATE phri_drivers_params phri_core phri_scenario phri_force_sensing phri_arm_control_params
                      phri_base_control_params phri_kinematics GTest::gtest_main)
target_compile_definitions(config_fuzz_tests PRIVATE PHRI_SOURCE_DIR="${PHRI_SOURCE_DIR}")
phri_target_warnings(config_fuzz_tests)
gtest_discover_tests(config_fuzz_tests PROPERTIES LABELS unit)
