# Integration tests: several processes over loopback DDS.
add_subdirectory(integration)
