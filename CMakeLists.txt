cmake_minimum_required(VERSION 3.22)
project(phri VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

option(PHRI_WERROR "Treat warnings in phri's own code as errors" ON)
include(PhriWarnings)
include(PhriIdl)

find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(orocos_kdl REQUIRED)

enable_testing()
include(GoogleTest)

# Where tests find configs and binaries.
set(PHRI_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_subdirectory(idl)
add_subdirectory(components)
add_subdirectory(tests)
add_subdirectory(bench)

# cmake --install: the components and the CLI to bin/, systemd units, the phri user, the host network
# settings and the Fast DDS profiles where systemd looks under the prefix (default /usr/local, which
# the units' ExecStart names), the shipped configs to share/phri/.
install(TARGETS phri phri-sim phri-arm-control phri-base-control phri-force-sensing phri-supervisor phri-speech
                phri-perception phri-lwa-driver phri-lwa-emulator phri-urg-driver phri-urg-emulator phri-ft-driver phri-ft-emulator
                phri-wheel-driver phri-wheel-emulator phri-bh8-driver phri-bh8-emulator RUNTIME DESTINATION bin)
install(FILES deploy/systemd/phri@.service deploy/systemd/phri.target DESTINATION lib/systemd/system)
install(FILES deploy/systemd/phri.sysusers.conf DESTINATION lib/sysusers.d RENAME phri.conf)
install(FILES deploy/sysctl/60-phri-network.conf DESTINATION lib/sysctl.d)
install(FILES deploy/fastdds/phri_profiles.xml deploy/systemd/phri.env.example DESTINATION share/phri)
install(DIRECTORY config/ DESTINATION share/phri/config)

# The layer rule, checked over the real link graph (tests/architecture): every target of the
# project with its sources and link libraries, written at generate time.
function(phri_collect_targets dir out)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(sub ${subdirs})
    phri_collect_targets(${sub} sub_targets)
    list(APPEND targets ${sub_targets})
  endforeach()
  set(${out} ${targets} PARENT_SCOPE)
endfunction()
phri_collect_targets(${CMAKE_CURRENT_SOURCE_DIR} phri_all_targets)
set(phri_link_graph "")
foreach(t ${phri_all_targets})
  get_target_property(type ${t} TYPE)
  if(type MATCHES "LIBRARY|EXECUTABLE")
    string(APPEND phri_link_graph "${t}\t${type}\t$<TARGET_PROPERTY:${t},SOURCE_DIR>\t$<JOIN:$<TARGET_PROPERTY:${t},SOURCES>,;>\t$<JOIN:$<TARGET_PROPERTY:${t},LINK_LIBRARIES>,;>\t$<JOIN:$<TARGET_PROPERTY:${t},INTERFACE_LINK_LIBRARIES>,;>\n")
  endif()
endforeach()
file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/link_graph.tsv CONTENT "${phri_link_graph}")
add_test(NAME architecture_layers
         COMMAND python3 ${PHRI_SOURCE_DIR}/tests/architecture/check_layers.py ${CMAKE_BINARY_DIR}/link_graph.tsv ${PHRI_SOURCE_DIR})
add_test(NAME architecture_layers_selftest
         COMMAND python3 ${PHRI_SOURCE_DIR}/tests/architecture/check_layers.py --self-test ${CMAKE_BINARY_DIR}/link_graph.tsv ${PHRI_SOURCE_DIR})
set_tests_properties(architecture_layers architecture_layers_selftest PROPERTIES LABELS unit)
add_test(NAME architecture_equations COMMAND python3 ${PHRI_SOURCE_DIR}/tests/architecture/check_equations.py ${PHRI_SOURCE_DIR})
add_test(NAME architecture_equations_selftest
         COMMAND python3 ${PHRI_SOURCE_DIR}/tests/architecture/check_equations.py ${PHRI_SOURCE_DIR} --self-test)
set_tests_properties(architecture_equations architecture_equations_selftest PROPERTIES LABELS unit)
