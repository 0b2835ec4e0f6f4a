# phri_arm_control: the chapter-4 controller (pure math) and the offline scenario runner.
# phri-arm-control: the process (DDS adapter).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
add_library(phri_arm_control STATIC src/controller.cpp src/obstacle_pull.cpp src/params.cpp src/scenario.cpp src/plot.cpp)
target_include_directories(phri_arm_control PUBLIC include)
target_link_libraries(phri_arm_control PUBLIC phri_kinematics phri_core_config phri_sim phri_force_sensing
                      PRIVATE nlohmann_json::nlohmann_json ${OpenCV_LIBS})
target_compile_options(phri_arm_control PRIVATE -fno-math-errno -fno-trapping-math -fno-tree-loop-distribute-patterns -O3)
phri_target_warnings(phri_arm_control)

add_executable(phri-arm-control src/main.cpp)
target_link_libraries(phri-arm-control PRIVATE phri_arm_control phri_core)
phri_target_warnings(phri-arm-control)

add_subdirectory(tests)
