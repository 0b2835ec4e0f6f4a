# phri_scenario_schema: the scenario files (one Scenario, arm or mobile) and their time line. Links
# the parameter libraries and the simulator's models, never a controller, so phri-sim can use it.
# phri_scenario: the offline runners, their metrics and run-folder writers (figure specs and
# metrics.json with nlohmann-json; scripts/phri_plot.py draws the figures with matplotlib); the layer
# above the controllers and the models.
add_library(phri_scenario_schema STATIC src/scenario.cpp)
target_include_directories(phri_scenario_schema PUBLIC include)
target_link_libraries(phri_scenario_schema PUBLIC phri_arm_control_params phri_base_control_params
                      phri_force_sensing_params phri_supervisor_params phri_sim phri_kinematics phri_core_config)
phri_target_warnings(phri_scenario_schema)

add_library(phri_scenario STATIC src/arm_runner.cpp src/campaign.cpp src/mobile_runner.cpp src/metrics.cpp src/run_folder.cpp src/plot.cpp)
target_include_directories(phri_scenario PUBLIC include)
target_link_libraries(phri_scenario PUBLIC phri_scenario_schema phri_arm_control phri_base_control phri_force_sensing phri_supervisor phri_sim
                      PRIVATE nlohmann_json::nlohmann_json)
phri_target_warnings(phri_scenario)

add_subdirectory(tests)

# The plotter beside the binaries, where renderFigures finds it.
configure_file(${PHRI_SOURCE_DIR}/scripts/phri_plot.py ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/phri_plot.py COPYONLY)

# phri_perception_eval: the perception campaign (the simulator's stereo pair through the pipeline).
add_library(phri_perception_eval STATIC src/perception_eval.cpp)
target_include_directories(phri_perception_eval PUBLIC include)
target_link_libraries(phri_perception_eval PUBLIC phri_perception phri_sim_camera)
phri_target_warnings(phri_perception_eval)
