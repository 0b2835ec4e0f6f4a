add_executable(base_control_tests test_ves.cpp)
target_link_libraries(base_control_tests PRIVATE phri_mobile_scenario GTest::gtest_main)
target_compile_definitions(base_control_tests PRIVATE PHRI_SOURCE_DIR="${PHRI_SOURCE_DIR}")
phri_target_warnings(base_control_tests)
gtest_discover_tests(base_control_tests PROPERTIES LABELS unit)

# Every mobile scenario file is a test that asserts its own expected metrics (the live ones too,
# offline).
file(GLOB mobile_scenarios CONFIGURE_DEPENDS ${PHRI_SOURCE_DIR}/config/scenarios/mobile_*.yaml
     ${PHRI_SOURCE_DIR}/config/scenarios/live_passage_left.yaml ${PHRI_SOURCE_DIR}/config/scenarios/demo.yaml)
foreach(f ${mobile_scenarios})
  get_filename_component(name ${f} NAME_WE)
  add_test(NAME scenario_${name}
           COMMAND $<TARGET_FILE:phri> scenario run ${f} --out ${CMAKE_BINARY_DIR}/runs/tests/${name} --check)
  set_tests_properties(scenario_${name} PROPERTIES LABELS scenario)
endforeach()
