# phri_base_control: the Virtual Elastic System and the dynamical-systems obstacle avoidance
# (chapter 6, pure) and the mobile scenario runner. phri-base-control: the process (DDS adapter).
add_library(phri_base_control STATIC src/ves.cpp)
target_include_directories(phri_base_control PUBLIC include)
target_link_libraries(phri_base_control PUBLIC phri_kinematics phri_core_config)
target_compile_options(phri_base_control PRIVATE -fno-math-errno -O3)
phri_target_warnings(phri_base_control)

find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
add_library(phri_mobile_scenario STATIC src/mobile_scenario.cpp)
target_include_directories(phri_mobile_scenario PUBLIC include)
target_link_libraries(phri_mobile_scenario PUBLIC phri_base_control phri_arm_control phri_sim phri_force_sensing
                      PRIVATE nlohmann_json::nlohmann_json ${OpenCV_LIBS})
phri_target_warnings(phri_mobile_scenario)

add_executable(phri-base-control src/main.cpp)
target_link_libraries(phri-base-control PRIVATE phri_base_control phri_core)
phri_target_warnings(phri-base-control)

add_subdirectory(tests)
