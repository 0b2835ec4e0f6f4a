# Google Benchmark binaries: built by the normal build, never run as tests.
add_executable(bench_kinematics kinematics.cpp ${PHRI_SOURCE_DIR}/components/kinematics/tests/kdl_chain.cpp)
target_include_directories(bench_kinematics PRIVATE ${PHRI_SOURCE_DIR}/components/kinematics/tests)
target_link_libraries(bench_kinematics PRIVATE phri_kinematics orocos-kdl benchmark::benchmark)
target_compile_definitions(bench_kinematics PRIVATE PHRI_SOURCE_DIR="${PHRI_SOURCE_DIR}")
phri_target_warnings(bench_kinematics)

add_executable(bench_arm_control arm_control.cpp ${PHRI_SOURCE_DIR}/components/kinematics/tests/kdl_chain.cpp)
target_include_directories(bench_arm_control PRIVATE ${PHRI_SOURCE_DIR}/components/kinematics/tests)
target_link_libraries(bench_arm_control PRIVATE phri_arm_control orocos-kdl benchmark::benchmark)
target_compile_definitions(bench_arm_control PRIVATE PHRI_SOURCE_DIR="${PHRI_SOURCE_DIR}")
phri_target_warnings(bench_arm_control)

add_executable(bench_sim sim.cpp)
target_link_libraries(bench_sim PRIVATE phri_sim phri_core_config benchmark::benchmark)
target_compile_definitions(bench_sim PRIVATE PHRI_SOURCE_DIR="${PHRI_SOURCE_DIR}")
phri_target_warnings(bench_sim)

add_executable(bench_base_control base_control.cpp)
target_link_libraries(bench_base_control PRIVATE phri_base_control phri_sim benchmark::benchmark)
phri_target_warnings(bench_base_control)

add_executable(bench_dds dds.cpp ${PHRI_SECURITY_INIT_SOURCES})
target_link_libraries(bench_dds PRIVATE phri_core OpenSSL::Crypto benchmark::benchmark)
phri_target_warnings(bench_dds)

add_executable(bench_perception perception.cpp)
target_link_libraries(bench_perception PRIVATE phri_perception phri_perception_eval phri_sim_camera opencv_calib3d benchmark::benchmark)
phri_target_warnings(bench_perception)
