# phri_force_sensing: orientation compensation (chapter 5), calibration fits and admittance (pure).
# phri-force-sensing: the process (DDS adapter).
add_library(phri_force_sensing STATIC src/compensation.cpp src/admittance.cpp)
target_include_directories(phri_force_sensing PUBLIC include)
target_link_libraries(phri_force_sensing PUBLIC phri_kinematics phri_core_config)
phri_target_warnings(phri_force_sensing)

add_executable(phri-force-sensing src/main.cpp)
target_link_libraries(phri-force-sensing PRIVATE phri_force_sensing phri_core)
phri_target_warnings(phri-force-sensing)

add_subdirectory(tests)
