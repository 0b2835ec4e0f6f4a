# The hardware drivers (issue: drivers). phri_can: the CAN port (SocketCAN, the socketpair test bus).
# phri_protocols: the devices' wire protocols, encoders and never-throwing decoders (std only: the
# fuzz targets build them alone with clang). phri_drivers: the drivers' logic over a port, pure of DDS.
# phri_emulators: the device emulators; they speak the protocols, never the drivers' logic.
# All four use the standard library and Linux headers only: the fuzz targets and the static
# binary of the kernel-CAN test build them alone.
add_library(phri_can STATIC src/can_port.cpp src/serial_port.cpp)
target_include_directories(phri_can PUBLIC include)
phri_target_warnings(phri_can)

add_library(phri_protocols STATIC src/powercube_protocol.cpp src/scip_protocol.cpp src/bh8_protocol.cpp src/canopen.cpp src/ati_can.cpp)
target_include_directories(phri_protocols PUBLIC include)
target_link_libraries(phri_protocols PUBLIC phri_can)
phri_target_warnings(phri_protocols)

add_library(phri_drivers STATIC src/lwa_driver.cpp src/urg_driver.cpp src/bh8_driver.cpp src/wheel_driver.cpp src/ft_driver.cpp)
target_include_directories(phri_drivers PUBLIC include)
target_link_libraries(phri_drivers PUBLIC phri_protocols)
phri_target_warnings(phri_drivers)

add_library(phri_emulators STATIC src/powercube_emulator.cpp src/urg_emulator.cpp src/bh8_emulator.cpp src/ds402_emulator.cpp src/ft_emulator.cpp)
target_include_directories(phri_emulators PUBLIC include)
target_link_libraries(phri_emulators PUBLIC phri_protocols)
phri_target_warnings(phri_emulators)

add_subdirectory(tests)

# The driver processes' configuration (strict YAML) and the processes: thin adapters.
add_library(phri_drivers_params INTERFACE)
target_include_directories(phri_drivers_params INTERFACE include)
target_link_libraries(phri_drivers_params INTERFACE phri_core_config)

add_executable(phri-lwa-driver src/lwa_driver_main.cpp)
target_link_libraries(phri-lwa-driver PRIVATE phri_drivers phri_drivers_params phri_kinematics phri_core)
phri_target_warnings(phri-lwa-driver)

add_executable(phri-lwa-emulator src/lwa_emulator_main.cpp)
target_link_libraries(phri-lwa-emulator PRIVATE phri_emulators phri_drivers_params phri_kinematics phri_core)
phri_target_warnings(phri-lwa-emulator)

add_executable(phri-urg-driver src/urg_driver_main.cpp)
target_link_libraries(phri-urg-driver PRIVATE phri_drivers phri_drivers_params phri_core)
phri_target_warnings(phri-urg-driver)

add_executable(phri-urg-emulator src/urg_emulator_main.cpp)
target_link_libraries(phri-urg-emulator PRIVATE phri_emulators phri_drivers_params phri_core)
phri_target_warnings(phri-urg-emulator)

add_executable(phri-ft-driver src/ft_driver_main.cpp)
target_link_libraries(phri-ft-driver PRIVATE phri_drivers phri_drivers_params phri_core)
phri_target_warnings(phri-ft-driver)

add_executable(phri-ft-emulator src/ft_emulator_main.cpp)
target_link_libraries(phri-ft-emulator PRIVATE phri_emulators phri_drivers_params phri_core)
phri_target_warnings(phri-ft-emulator)

add_executable(phri-wheel-driver src/wheel_driver_main.cpp)
target_link_libraries(phri-wheel-driver PRIVATE phri_drivers phri_drivers_params phri_core)
phri_target_warnings(phri-wheel-driver)

add_executable(phri-wheel-emulator src/wheel_emulator_main.cpp)
target_link_libraries(phri-wheel-emulator PRIVATE phri_emulators phri_drivers_params phri_core)
phri_target_warnings(phri-wheel-emulator)

add_executable(phri-bh8-driver src/bh8_driver_main.cpp)
target_link_libraries(phri-bh8-driver PRIVATE phri_drivers phri_drivers_params phri_core)
phri_target_warnings(phri-bh8-driver)

add_executable(phri-bh8-emulator src/bh8_emulator_main.cpp)
target_link_libraries(phri-bh8-emulator PRIVATE phri_emulators phri_drivers_params phri_core)
phri_target_warnings(phri-bh8-emulator)
