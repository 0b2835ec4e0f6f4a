# phri: the front-end command line (launch, topic, kinematics, ...).
add_executable(phri src/main.cpp src/launch.cpp src/topic.cpp src/kinematics_cli.cpp src/scenario_cli.cpp src/run_cli.cpp src/run_mobile.cpp src/calibrate_cli.cpp src/params_cli.cpp src/campaign_cli.cpp src/live_recorder.cpp src/timing_report.cpp src/perception_cli.cpp src/estop_cli.cpp src/task_cli.cpp src/monitor_cli.cpp src/record_cli.cpp src/mcap.cpp src/security_cli.cpp ${PHRI_SECURITY_INIT_SOURCES})
target_include_directories(phri PRIVATE src)
target_link_libraries(phri PRIVATE phri_core OpenSSL::Crypto phri_kinematics phri_scenario phri_supervisor_params phri_drivers_params phri_force_sensing phri_perception_eval opencv_imgcodecs opencv_videoio CLI11::CLI11 nlohmann_json::nlohmann_json yaml-cpp)
phri_target_warnings(phri)
