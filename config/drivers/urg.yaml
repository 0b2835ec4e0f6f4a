# phri-urg-driver: the Hokuyo URG-04LX over SCIP 2.0. On the robot `serial` is its USB port; here
# the line phri-urg-emulator makes (pty:NAME; "-<domain>" is appended).
serial: pty:urg
frame_id: laser
scan_deadline_s: 0.3   # three scan periods: phri-base-control's scan gate stops the platform sooner
connect_timeout_s: 10
