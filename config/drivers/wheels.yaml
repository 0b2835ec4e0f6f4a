# phri-wheel-driver: the platform's two wheel drives (CANopen CiA 402, profile velocity mode) at
# the VES's rate; geometry, limits and deadline those of phri-sim's platform (platform.base). On the
# robot `can` names the kernel interface; here the test bus phri-wheel-emulator listens on.
can: unix:wheels
nodes: [1, 2]                  # left, right
rate_hz: 50
encoder_counts_per_rev: 4096
gear_ratio: 50
wheel_radius_mm: 100
track_mm: 500
max_wheel_speed_rad_s: 8
max_wheel_acceleration_rad_s2: 12
command_deadline_s: 0.04       # two periods without cmd_vel: to rest at the wheels' deceleration
reply_timeout_s: 0.004
drive_silent_s: 0.04           # a drive without a PDO this long: both quick-stop, naming it
heartbeat_ms: 20
drive_rpdo_deadline_ms: 100    # the drives stop on their own when this driver falls silent
start_x_mm: 0                  # odom_pose starts here (the start pose)
start_y_mm: 0
start_yaw_deg: 0
frame_id: odom
connect_timeout_s: 10
