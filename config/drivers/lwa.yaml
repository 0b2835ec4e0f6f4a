# phri-lwa-driver: the Light Weight Arm's seven PowerCube modules (addresses 1..7, base first).
# On the robot `can` names the kernel interface (can0); here the test bus the emulator listens on.
robot: ../robots/aros.yaml
can: unix:lwa
rate_hz: 100
command_deadline_s: 0.03   # phri-sim's drives' deadline (3 controller periods)
reply_timeout_s: 0.004
module_silent_s: 0.03
home: true
