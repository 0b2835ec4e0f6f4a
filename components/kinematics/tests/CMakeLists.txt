add_executable(kinematics_tests test_kdl_crosscheck.cpp test_gradients.cpp test_ik.cpp test_pinv.cpp test_rotation_log.cpp test_sin_cos.cpp
                                test_singularities.cpp test_singularity_search.cpp test_robot_yaml.cpp test_no_allocation.cpp kdl_chain.cpp)
target_link_libraries(kinematics_tests PRIVATE phri_kinematics phri_core_config orocos-kdl GTest::gtest_main)
target_compile_definitions(kinematics_tests PRIVATE PHRI_SOURCE_DIR="${PHRI_SOURCE_DIR}")
phri_target_warnings(kinematics_tests)
gtest_discover_tests(kinematics_tests PROPERTIES LABELS unit)

# The CLI's messages and JSON shapes.
add_test(NAME kinematics_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_cli.sh $<TARGET_FILE:phri> ${PHRI_SOURCE_DIR})
set_tests_properties(kinematics_cli PROPERTIES LABELS unit)
