# phri-arm-control: the chapter-4 controller on the LWA. Every key but robot is optional;
# defaults are in code (components/arm_control/include/phri/arm_control/controller.hpp).
robot: ../robots/aros.yaml
rate_hz: 100
default_task_timeout_s: 0.5
max_obstacles: 64
controller:
  joint_limits: {enabled: true, k_j1: 0.4, k_j2: 0.05, k_j3_rad_s: 0.3, k_j4: 0.2}
  singularity: {enabled: true, k_s1_rad_s: 0.3, k_s2: 0.2}
  obstacles: {enabled: true, k_off_mm: 200, k_r1: 2, k_r2_mm: 6, k_o3_rad_s: 0.3, k_o4: 0.001}
  obstacle_filter: {enabled: true, k_f1_s: 3, k_f2: 0.1}
  hard_limits: {enabled: true}
