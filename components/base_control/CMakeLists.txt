# phri_base_control_params: the VES parameters (plain aggregates, YAML). phri_base_control: the
# Virtual Elastic System, the dynamical-systems obstacle avoidance and the platform guard (chapter 6,
# pure). phri-base-control: the process (DDS adapter).
add_library(phri_base_control_params STATIC src/ves_params.cpp)
target_include_directories(phri_base_control_params PUBLIC include)
target_link_libraries(phri_base_control_params PUBLIC phri_core_config)
phri_target_warnings(phri_base_control_params)

add_library(phri_base_control STATIC src/ves.cpp src/ves_springs.cpp src/ds_repulsion.cpp src/platform_guard.cpp src/scan.cpp src/scan_motion.cpp src/scan_memory.cpp
            src/decoupling_twist.cpp src/input_gate.cpp src/drive_follow.cpp src/resume_after_gap.cpp)
target_include_directories(phri_base_control PUBLIC include)
target_link_libraries(phri_base_control PUBLIC phri_base_control_params phri_kinematics phri_core_config)
target_compile_options(phri_base_control PRIVATE -fno-math-errno -O3)
phri_target_warnings(phri_base_control)

add_executable(phri-base-control src/main.cpp)
target_link_libraries(phri-base-control PRIVATE phri_base_control phri_core)
phri_target_warnings(phri-base-control)

add_subdirectory(tests)
