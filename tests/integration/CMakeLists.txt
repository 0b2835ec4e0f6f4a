# Multi-process tests on localhost over loopback DDS (label: integration). Each test picks its
# own domain id so `ctest -j2` runs never cross-talk.
add_executable(integration_tests test_deadline_after_sigkill.cpp test_launcher.cpp test_arm_control_process.cpp test_live_run.cpp test_sim_fault.cpp test_live_mobile.cpp test_calibrate.cpp test_force_sensing_process.cpp test_fault_matrix.cpp test_live_perception.cpp test_perception_process.cpp test_estop.cpp test_live_speech.cpp test_live_grasp.cpp test_live_transport.cpp test_live_drawing.cpp test_live_ready.cpp test_service_notify.cpp test_monitor.cpp test_multi_host.cpp test_lwa_driver_process.cpp test_urg_driver_process.cpp test_ft_driver_process.cpp test_wheel_driver_process.cpp test_bh8_driver_process.cpp process_util.cpp)
target_link_libraries(integration_tests PRIVATE phri_core_config nlohmann_json::nlohmann_json phri_camera opencv_imgcodecs GTest::gtest_main)
target_compile_definitions(integration_tests PRIVATE
  PHRI_SOURCE_DIR="${PHRI_SOURCE_DIR}" PHRI_BIN="$<TARGET_FILE:phri>"
  PHRI_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}" PHRI_RETRY_LOG="${CMAKE_BINARY_DIR}/test-retries.log"
  PHRI_NPM_DIR="${CMAKE_BINARY_DIR}/npm")
phri_target_warnings(integration_tests)
add_dependencies(integration_tests phri phri-arm-control phri-sim phri-base-control phri-force-sensing phri-perception
                 phri-supervisor phri-speech phri-lwa-driver phri-lwa-emulator phri-urg-driver phri-urg-emulator phri-ft-driver phri-ft-emulator
                 phri-wheel-driver phri-wheel-emulator phri-bh8-driver phri-bh8-emulator)
# Timing-sensitive (deadlines on loopback): run one at a time, never beside another test. The
# LiveSoak suite is not in ctest: `make soak-base-stall` and `make soak-arm-stall` run it 20 times each; nor is the full fault
# matrix (`make fault-matrix`, 16 cells x 3 runs), only its FaultMatrixSmoke cells; nor the
# emergency-stop campaign (`make estop-campaign`, 50 trials), only EstopSmoke. `make drivers-live`
# repeats the passage through the laser's, the F/T sensor's, the wheels' and the arm's drivers and
# the grasp through the hand's driver 5 times each, and the runs through one driver alone
# (DriversLiveAlone: the laser's, the arm's; in ctest the passage through every driver covers both).
# The transport with the handle seen through images (LiveTransportImages) runs in `make
# transport-live`, 5 times; ctest has the transport from the ground truth.
gtest_discover_tests(integration_tests TEST_FILTER "-LiveSoak.*:*/FaultMatrix.*:EstopCampaign.*:DriversLiveAlone.*:LiveTransportImages.*"
                     PROPERTIES LABELS integration RUN_SERIAL TRUE DISCOVERY_TIMEOUT 30)
