add_executable(arm_control_tests test_controller.cpp test_obstacle_pull.cpp test_scenario_file.cpp)
target_link_libraries(arm_control_tests PRIVATE phri_arm_control GTest::gtest_main)
target_compile_definitions(arm_control_tests PRIVATE PHRI_SOURCE_DIR="${PHRI_SOURCE_DIR}")
phri_target_warnings(arm_control_tests)
gtest_discover_tests(arm_control_tests PROPERTIES LABELS unit)

# Every scenario file is a test that asserts its own expected metrics.
file(GLOB scenario_files CONFIGURE_DEPENDS ${PHRI_SOURCE_DIR}/config/scenarios/arm_*.yaml)
foreach(f ${scenario_files})
  get_filename_component(name ${f} NAME_WE)
  add_test(NAME scenario_${name}
           COMMAND $<TARGET_FILE:phri> scenario run ${f} --out ${CMAKE_BINARY_DIR}/runs/tests/${name} --check)
  set_tests_properties(scenario_${name} PROPERTIES LABELS scenario)
endforeach()
