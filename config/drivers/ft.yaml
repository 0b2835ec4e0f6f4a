# phri-ft-driver: the wrist F/T sensor (ATI Net CAN OEM) at the control rate. On the robot `can`
# names the kernel interface; here the test bus phri-ft-emulator listens on.
can: unix:ft
base: 32             # 0x20: frames 0x200..0x20F
calibration: ""        # the sensor's own (read at start); or a calibration file
rate_hz: 100
stale_s: 0.03          # three periods
reply_timeout_s: 0.008 # a read waits this long for its two frames (less than a period)
tare_samples: 0        # phri-force-sensing zeroes and compensates the wrench itself
frame_id: ft_sensor
connect_timeout_s: 10
