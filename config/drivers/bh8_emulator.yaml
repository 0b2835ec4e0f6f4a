# phri-bh8-emulator: the BarrettHand on a pty, with an object that each finger meets half-closed
# (a handle of about 60 mm).
serial: pty:bh8
rate_hz: 200
object_counts: [9000, 9000, 9000]
