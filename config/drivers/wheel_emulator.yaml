# phri-wheel-emulator: the platform's two CiA 402 wheel drives on the test bus.
can: unix:wheels
nodes: [1, 2]
rate_hz: 1000
