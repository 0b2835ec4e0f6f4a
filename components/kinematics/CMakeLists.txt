# phri_kinematics: chain model, FK, Jacobians, pseudo-inverse, manipulability, arm-angle IK.
# Pure math: no DDS (it links only the DDS-free config part of core).
add_library(phri_kinematics STATIC src/model.cpp src/forward_kinematics.cpp src/pseudo_inverse.cpp src/manipulability.cpp
            src/rotations.cpp src/arm_angle_ik.cpp src/singularity.cpp
            src/singularity_search.cpp)
target_include_directories(phri_kinematics PUBLIC include)
target_link_libraries(phri_kinematics PUBLIC Eigen3::Eigen PRIVATE phri_core_config)
target_compile_options(phri_kinematics PRIVATE -fno-math-errno -fno-trapping-math -fno-tree-loop-distribute-patterns -O3)
phri_target_warnings(phri_kinematics)

add_subdirectory(tests)
