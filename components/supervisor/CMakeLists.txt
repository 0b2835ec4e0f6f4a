# phri_supervisor_params: phrases and speech-rule thresholds (plain aggregates, YAML). phri_supervisor:
# the speech rules of §6.5 and the task state machines (pure: no DDS, no simulator, no controller).
# phri-supervisor and phri-speech: the processes (DDS adapters).
add_library(phri_supervisor_params STATIC src/speech_params.cpp)
target_include_directories(phri_supervisor_params PUBLIC include)
target_link_libraries(phri_supervisor_params PUBLIC phri_core_config)
phri_target_warnings(phri_supervisor_params)

add_library(phri_supervisor STATIC src/speech_rules.cpp)
target_include_directories(phri_supervisor PUBLIC include)
target_link_libraries(phri_supervisor PUBLIC phri_supervisor_params phri_core_config)
phri_target_warnings(phri_supervisor)

add_subdirectory(tests)
