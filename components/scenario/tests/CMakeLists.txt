add_executable(scenario_tests test_scenario_file.cpp test_config_write.cpp)
target_link_libraries(scenario_tests PRIVATE phri_scenario GTest::gtest_main)
target_compile_definitions(scenario_tests PRIVATE PHRI_SOURCE_DIR="${PHRI_SOURCE_DIR}")
phri_target_warnings(scenario_tests)
gtest_discover_tests(scenario_tests PROPERTIES LABELS unit)

# Every scenario file that runs offline is a test that asserts its own expected metrics (the live
# mobile ones too, offline).
file(GLOB scenario_files CONFIGURE_DEPENDS ${PHRI_SOURCE_DIR}/config/scenarios/arm_*.yaml
     ${PHRI_SOURCE_DIR}/config/scenarios/mobile_*.yaml ${PHRI_SOURCE_DIR}/config/scenarios/live_passage_left.yaml
     ${PHRI_SOURCE_DIR}/config/scenarios/demo.yaml)
foreach(f ${scenario_files})
  get_filename_component(name ${f} NAME_WE)
  add_test(NAME scenario_${name}
           COMMAND $<TARGET_FILE:phri> scenario run ${f} --out ${CMAKE_BINARY_DIR}/runs/tests/${name} --check)
  set_tests_properties(scenario_${name} PROPERTIES LABELS scenario)
endforeach()
