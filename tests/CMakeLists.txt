# Integration tests: several processes over loopback DDS.
add_subdirectory(integration)
add_subdirectory(fuzz)
add_subdirectory(interop)

# Behaviour kept: every offline scenario's metrics.json against its golden file (1e-9 relative).
add_test(NAME golden_metrics
         COMMAND bash ${PHRI_SOURCE_DIR}/tests/golden/check.sh $<TARGET_FILE:phri> ${CMAKE_BINARY_DIR}/runs/golden)
add_test(NAME golden_metrics_diff_selftest COMMAND python3 ${PHRI_SOURCE_DIR}/tests/golden/selftest.py)
set_tests_properties(golden_metrics golden_metrics_diff_selftest PROPERTIES LABELS unit)
# docs/reproduction.md is what `make reproduce` writes now (scripts/reproduce.py --check).
add_test(NAME reproduction_current
         COMMAND python3 ${PHRI_SOURCE_DIR}/scripts/reproduce.py $<TARGET_FILE:phri> --check ${PHRI_SOURCE_DIR}/docs/reproduction.md
                 --work ${CMAKE_BINARY_DIR}/runs/reproduce_check --jobs 2)
set_tests_properties(reproduction_current PROPERTIES LABELS unit)
add_test(NAME reproduction_bad_config COMMAND bash ${PHRI_SOURCE_DIR}/tests/cli/test_reproduce_config.sh $<TARGET_FILE:phri> ${PHRI_SOURCE_DIR})
set_tests_properties(reproduction_bad_config PROPERTIES LABELS unit)
add_test(NAME cli_exit_codes COMMAND bash ${PHRI_SOURCE_DIR}/tests/cli/test_exit_codes.sh $<TARGET_FILE:phri> ${PHRI_SOURCE_DIR})
set_tests_properties(cli_exit_codes PROPERTIES LABELS unit)
add_test(NAME supervisor_bad_input COMMAND bash ${PHRI_SOURCE_DIR}/tests/cli/test_supervisor_bad_input.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} 227)
set_tests_properties(supervisor_bad_input PROPERTIES LABELS integration RUN_SERIAL TRUE)
add_test(NAME systemd_units COMMAND bash ${PHRI_SOURCE_DIR}/tests/cli/test_systemd_units.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} ${PHRI_SOURCE_DIR})
set_tests_properties(systemd_units PROPERTIES LABELS unit)
add_test(NAME cmake_install COMMAND bash ${PHRI_SOURCE_DIR}/tests/cli/test_install.sh ${CMAKE_BINARY_DIR})
set_tests_properties(cmake_install PROPERTIES LABELS unit)
add_test(NAME parameter_reference COMMAND bash ${PHRI_SOURCE_DIR}/tests/cli/test_parameter_reference.sh $<TARGET_FILE:phri> ${PHRI_SOURCE_DIR})
set_tests_properties(parameter_reference PROPERTIES LABELS unit)
# A tool joining a running system meets it within 1.5 s (the profiles' 0.5 s participant announcements).
add_test(NAME late_join_discovery COMMAND bash ${PHRI_SOURCE_DIR}/tests/cli/test_late_join.sh $<TARGET_FILE:phri> 230)
set_tests_properties(late_join_discovery PROPERTIES LABELS integration)
add_test(NAME topic_watch_profile COMMAND bash ${PHRI_SOURCE_DIR}/tests/cli/test_topic_watch_profile.sh $<TARGET_FILE:phri> 226
         WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(topic_watch_profile PROPERTIES LABELS unit)
# phri record / replay against the MCAP reference reader (npm packages that `make test` installs
# into the build tree): a live run of its own, so serial with the other live tests.
add_test(NAME mcap_record_replay
         COMMAND bash ${PHRI_SOURCE_DIR}/tests/cli/test_mcap.sh $<TARGET_FILE:phri> ${CMAKE_BINARY_DIR} ${PHRI_SOURCE_DIR} 228 229)
set_tests_properties(mcap_record_replay PROPERTIES LABELS integration RUN_SERIAL TRUE)
# DDS Security: a secured run with three intruders publishing cmd_vel, and one intruder against an
# open run (two live runs of their own, so serial with the other live tests).
add_test(NAME dds_security_intruders
         COMMAND bash ${PHRI_SOURCE_DIR}/tests/security/test_security.sh $<TARGET_FILE:phri> ${PHRI_SOURCE_DIR} 223 224)
set_tests_properties(dds_security_intruders PROPERTIES LABELS integration RUN_SERIAL TRUE)
add_test(NAME run_folder_plots COMMAND bash ${PHRI_SOURCE_DIR}/tests/golden/plots_test.sh $<TARGET_FILE:phri> ${PHRI_SOURCE_DIR})
set_tests_properties(run_folder_plots PROPERTIES LABELS unit)
# The arm campaign (docs/scenarios.md, "Campaigns"): 1000 random seeds from the stated envelope, every
# invariant held (about 5 s on 2 cores); and the same campaign without the clearance stage and the
# obstacle priority must find contacts, so the campaign can fail.
add_test(NAME arm_campaign_1000
         COMMAND $<TARGET_FILE:phri> campaign arm --seeds 1000 --out ${CMAKE_BINARY_DIR}/runs/campaign_arm
         WORKING_DIRECTORY ${PHRI_SOURCE_DIR})
add_test(NAME arm_campaign_finds_contacts_without_the_clearance_stage
         COMMAND bash ${PHRI_SOURCE_DIR}/tests/cli/test_campaign_can_fail.sh $<TARGET_FILE:phri>
                 ${CMAKE_BINARY_DIR}/runs/campaign_arm_thesis
         WORKING_DIRECTORY ${PHRI_SOURCE_DIR})
set_tests_properties(arm_campaign_1000 arm_campaign_finds_contacts_without_the_clearance_stage PROPERTIES LABELS unit)
add_test(NAME mobile_campaign_smoke
         COMMAND bash ${PHRI_SOURCE_DIR}/tests/cli/test_campaign_mobile_smoke.sh $<TARGET_FILE:phri>
                 ${CMAKE_BINARY_DIR}/runs/campaign_mobile_smoke
         WORKING_DIRECTORY ${PHRI_SOURCE_DIR})
set_tests_properties(mobile_campaign_smoke PROPERTIES LABELS unit)

# The drivers: a libFuzzer smoke of every decoder (200 000 executions each; `make fuzz` runs 10
# million), and the LWA driver against its emulator on a real kernel CAN stack (vcan0) in a VM
# booted from Debian's kernel package under qemu (docs/drivers.md).
add_test(NAME fuzz_decoders_smoke COMMAND bash ${PHRI_SOURCE_DIR}/scripts/fuzz.sh ${CMAKE_BINARY_DIR}/fuzz 200000)
set_tests_properties(fuzz_decoders_smoke PROPERTIES LABELS fuzz TIMEOUT 300)
add_test(NAME lwa_driver_vcan_vm COMMAND bash ${PHRI_SOURCE_DIR}/tests/vm/run_vcan_test.sh ${CMAKE_BINARY_DIR} ${PHRI_SOURCE_DIR})
# Alone: qemu's TCG timing on a 2-core host loaded by other tests makes replies late (counted).
set_tests_properties(lwa_driver_vcan_vm PROPERTIES LABELS vm TIMEOUT 900 RUN_SERIAL TRUE)
