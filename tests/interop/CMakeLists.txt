# ROS 2 interoperability with a second DDS implementation (Cyclone DDS, Debian's cyclonedds-dev and
# cyclonedds-tools for idlc): a C participant built from its own IDL of the ROS 2 types.
enable_language(C)
find_package(CycloneDDS REQUIRED)
idlc_generate(TARGET phri_interop_ros2_types FILES ${CMAKE_CURRENT_SOURCE_DIR}/ros2_types.idl DEFAULT_EXTENSIBILITY final)
add_executable(cyclone_peer cyclone_peer.c)
target_link_libraries(cyclone_peer PRIVATE phri_interop_ros2_types CycloneDDS::ddsc m)
target_compile_options(cyclone_peer PRIVATE -Wall -Wextra -Werror)
add_test(NAME cyclone_dds_interop
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_cyclone.sh $<TARGET_FILE:phri> $<TARGET_FILE:cyclone_peer> ${PHRI_SOURCE_DIR} 231)
set_tests_properties(cyclone_dds_interop PROPERTIES LABELS integration RUN_SERIAL TRUE)
