# phri_arm_control_params: the controller's parameters (plain aggregates, YAML). phri_arm_control: the
# chapter-4 controller, pure math (Eigen + core config; no DDS, OpenCV, JSON or simulator).
# phri-arm-control: the process (DDS adapter).
add_library(phri_arm_control_params STATIC src/params.cpp)
target_include_directories(phri_arm_control_params PUBLIC include)
target_link_libraries(phri_arm_control_params PUBLIC phri_kinematics phri_core_config)
phri_target_warnings(phri_arm_control_params)

add_library(phri_arm_control STATIC src/controller.cpp src/nullspace_scaling.cpp src/joint_limit_avoidance.cpp
            src/singularity_avoidance.cpp src/obstacle_avoidance.cpp src/obstacle_avoidance_kernels.cpp
            src/hard_stage.cpp src/clearance_constraint.cpp src/nearest_feasible_point.cpp src/braking_continuation.cpp src/joint_state_gate.cpp src/producer_watch.cpp)
target_include_directories(phri_arm_control PUBLIC include)
target_link_libraries(phri_arm_control PUBLIC phri_arm_control_params phri_kinematics phri_core_config)
target_compile_options(phri_arm_control PRIVATE -fno-math-errno -fno-trapping-math -fno-tree-loop-distribute-patterns -O3)
phri_target_warnings(phri_arm_control)

add_executable(phri-arm-control src/main.cpp)
target_link_libraries(phri-arm-control PRIVATE phri_arm_control phri_core)
phri_target_warnings(phri-arm-control)

add_subdirectory(tests)
