# phri_sim: the simulated arm (pure). phri-sim: the simulator process on the real topics.
add_library(phri_sim STATIC src/arm_sim.cpp)
target_include_directories(phri_sim PUBLIC include)
target_link_libraries(phri_sim PUBLIC phri_kinematics)
phri_target_warnings(phri_sim)

add_executable(phri-sim src/main.cpp)
target_link_libraries(phri-sim PRIVATE phri_sim phri_arm_control phri_core)
phri_target_warnings(phri-sim)

add_subdirectory(tests)
