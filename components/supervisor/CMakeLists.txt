# phri_supervisor_params: phrases, speech-rule thresholds and the processes' configs (plain
# aggregates, YAML). phri_supervisor: the speech rules of §6.5 and the task requests (pure: no DDS,
# no simulator, no controller). phri_speech_synth: espeak-ng (text -> samples, WAV files).
# phri-supervisor and phri-speech: the processes (DDS adapters).
add_library(phri_supervisor_params STATIC src/speech_params.cpp)
target_include_directories(phri_supervisor_params PUBLIC include)
target_link_libraries(phri_supervisor_params PUBLIC phri_core_config)
phri_target_warnings(phri_supervisor_params)

add_library(phri_supervisor STATIC src/speech_rules.cpp src/task_manager.cpp src/track_grasp_drop.cpp src/joint_transportation.cpp src/fragile_drawing.cpp src/ready_from_compact.cpp)
target_include_directories(phri_supervisor PUBLIC include)
target_link_libraries(phri_supervisor PUBLIC phri_supervisor_params phri_core_config)
phri_target_warnings(phri_supervisor)

find_library(ESPEAK_NG_LIBRARY espeak-ng REQUIRED)
add_library(phri_speech_synth STATIC src/speech_synth.cpp)
target_include_directories(phri_speech_synth PUBLIC include)
target_link_libraries(phri_speech_synth PUBLIC phri_core_config PRIVATE ${ESPEAK_NG_LIBRARY})
phri_target_warnings(phri_speech_synth)

add_executable(phri-supervisor src/supervisor_main.cpp)
target_link_libraries(phri-supervisor PRIVATE phri_supervisor phri_core)
phri_target_warnings(phri-supervisor)

add_executable(phri-speech src/speech_main.cpp)
target_link_libraries(phri-speech PRIVATE phri_speech_synth phri_supervisor_params phri_core)
phri_target_warnings(phri-speech)

add_subdirectory(tests)
