robot: ../../../config/robots/aros.yaml
rate_hz: 100
controller:
  hard_limits:
    enabled: false
