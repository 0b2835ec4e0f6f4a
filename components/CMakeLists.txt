# Each component: its library, its process(es) and its tests. The layers, one direction only
# (docs/architecture.md): core -> kinematics -> {sim models, arm_control, force_sensing, base_control, supervisor}
# -> scenario -> processes and the CLI. tests/architecture checks it over the link graph.
add_subdirectory(core)
add_subdirectory(kinematics)
add_subdirectory(perception)
add_subdirectory(sim)
add_subdirectory(arm_control)
add_subdirectory(force_sensing)
add_subdirectory(base_control)
add_subdirectory(supervisor)
add_subdirectory(drivers)
add_subdirectory(scenario)
add_subdirectory(cli)
