# phri_force_sensing_params: the admittance's parameters (plain aggregate, YAML). phri_force_sensing:
# orientation compensation (chapter 5), calibration fits and admittance (pure).
# phri-force-sensing: the process (DDS adapter).
add_library(phri_force_sensing_params STATIC src/admittance_params.cpp)
target_include_directories(phri_force_sensing_params PUBLIC include)
target_link_libraries(phri_force_sensing_params PUBLIC phri_core_config Eigen3::Eigen)
phri_target_warnings(phri_force_sensing_params)

add_library(phri_force_sensing STATIC src/compensation.cpp src/admittance.cpp src/input_gate.cpp)
target_include_directories(phri_force_sensing PUBLIC include)
target_link_libraries(phri_force_sensing PUBLIC phri_force_sensing_params phri_kinematics phri_core_config)
phri_target_warnings(phri_force_sensing)

add_executable(phri-force-sensing src/main.cpp)
target_link_libraries(phri-force-sensing PRIVATE phri_force_sensing phri_core)
phri_target_warnings(phri-force-sensing)

add_subdirectory(tests)
