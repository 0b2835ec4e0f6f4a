# phri_sim: the simulated robot and world (pure: arm, platform, laser, F/T sensor, human). phri-sim: the simulator process on the real topics.
add_library(phri_sim STATIC src/arm_sim.cpp src/world.cpp src/laser.cpp src/base_sim.cpp src/ft_sensor.cpp src/bh8.cpp src/neck_sim.cpp src/transport_person.cpp)
target_include_directories(phri_sim PUBLIC include)
target_link_libraries(phri_sim PUBLIC phri_kinematics phri_core_config)
phri_target_warnings(phri_sim)

# phri_sim_camera: the simulated stereo pair (ray-cast through perception's camera model; OpenCV).
add_library(phri_sim_camera STATIC src/stereo_render.cpp)
target_include_directories(phri_sim_camera PUBLIC include)
target_link_libraries(phri_sim_camera PUBLIC phri_camera)
phri_target_warnings(phri_sim_camera)

add_executable(phri-sim src/main.cpp src/arm_player.cpp src/arm_stage.cpp src/platform_stage.cpp)
target_link_libraries(phri-sim PRIVATE phri_scenario_schema phri_sim phri_core)
phri_target_warnings(phri-sim)

add_subdirectory(tests)
