# phri-lwa-emulator: the seven PowerCube modules, emulated on the test bus, powered on in the
# demo's start pose (config/scenarios/demo.yaml).
robot: ../robots/aros.yaml
can: unix:lwa
start_deg: [-20, -50, 0, -70, 0, -30, 0]
homing_time_s: 0.2
