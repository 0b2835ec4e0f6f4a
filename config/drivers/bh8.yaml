# phri-bh8-driver: the BarrettHand BH8-262 in supervisory mode, on the gripper topics. On the robot
# `serial` names the hand's port; here the pty phri-bh8-emulator makes.
serial: pty:bh8
baud: 9600
rate_hz: 30              # phri/gripper/state; the positions are read between commands
prompt_timeout_s: 2.0
motion_timeout_s: 10.0   # HI, C, O, M: the hand's own motion takes 1-3 s
connect_timeout_s: 10
