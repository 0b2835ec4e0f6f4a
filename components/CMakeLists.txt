# Each component: its library, its process(es) and its tests. core depends on no other component.
add_subdirectory(core)
add_subdirectory(kinematics)
add_subdirectory(arm_control)
add_subdirectory(cli)
add_subdirectory(sim)
add_subdirectory(force_sensing)
add_subdirectory(base_control)
