# phri_core_config: strict YAML config, logging, the fixed-rate loop, host stalls. No DDS, usable by the
# algorithm libraries. phri_core: adds the DDS layer and the process frame.
add_library(phri_core_config STATIC src/config.cpp src/log.cpp src/host_stall.cpp src/atomic_file.cpp src/estop.cpp)
target_include_directories(phri_core_config PUBLIC include)
find_package(Threads REQUIRED)
target_link_libraries(phri_core_config PUBLIC yaml-cpp spdlog::spdlog Threads::Threads)
phri_target_warnings(phri_core_config)

add_library(phri_core STATIC src/topics.cpp src/security.cpp src/dds.cpp src/process.cpp src/service_notify.cpp)
target_include_directories(phri_core PUBLIC include)
target_link_libraries(phri_core PUBLIC phri_core_config phri_msgs fastrtps fastcdr PRIVATE CLI11::CLI11)
target_compile_definitions(phri_core PRIVATE
  PHRI_DEFAULT_PROFILES_FILE="${PHRI_SOURCE_DIR}/deploy/fastdds/phri_profiles.xml")
phri_target_warnings(phri_core)

# `phri security init` (OpenSSL) is compiled into the executables that make security directories
# (phri, bench_dds, core_tests) from src/security_init.cpp: phri_core's components do not link OpenSSL.
find_package(OpenSSL REQUIRED)
set(PHRI_SECURITY_INIT_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/security_init.cpp CACHE INTERNAL "")

add_subdirectory(tests)
