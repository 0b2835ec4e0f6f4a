# Regression: mobile campaign seed 442 (failed before: a limit cycle after the stop, the arm unable to raise the hand to the person's).
# Written by the campaign (every key, as it ran), the robot path made relative.
name: mobile_campaign_seed_442
description: 'mobile campaign seed 442: 1seg (failed before: a limit cycle after the stop, the arm unable to raise
  the hand to the person''s)'
robot: ../robots/aros.yaml
dt_s: 0.01
duration_s: 11.370706725124869
baseline: false
link_radius_mm: 40
initial:
  q_deg: [-20, -50, 0, -70, 0, -30, 0]
controller:
  joint_limits:
    enabled: true
    k_j1: 0.4
    k_j2: 0.05
    k_j3_rad_s: 0.3
    k_j4: 0.2
    mid_range_weight: 0
  singularity:
    enabled: true
    k_s1_rad_s: 0.3
    k_s2: 0.2
  obstacles:
    enabled: true
    k_off_mm: 200
    k_r1: 2
    k_r2_mm: 6
    k_o3_rad_s: 0.3
    k_o4: 0.001
    segment_se: true
    segment_ew: true
    segment_wh: true
    point_e: true
    point_w: true
    priority: true
  obstacle_filter:
    enabled: true
    k_f1_s: 3
    k_f2: 0.1
  clearance:
    enabled: true
    link_radius_mm: 40
    safety_margin_mm: 20
    influence_mm: 150
    approach_speed_mm_s: 400
    obstacles_per_segment: 3
    filter_time_s: 0.15
  reach:
    enabled: false
    max_fraction: 0.91
    influence_mm: 60
    gain_1_s: 5
  hard_limits:
    enabled: true
  task:
    target_gain_1_s: 1
    target_max_speed_mm_s: 100
    joint_move_gain_1_s: 1
    joint_move_speed_fraction: 0.5
    tracking_gain_1_s: 5
    hand_max_speed_mm_s: 500
    hand_max_rate_rad_s: 3
    absurd_speed_mm_s: 5000
    absurd_rate_rad_s: 30
  damped_pseudo_inverse: true
  epsilon: 0.001
arm_obstacles: []
platform:
  start:
    x_mm: 0
    y_mm: 0
    yaw_deg: 0
  arm_base_height_mm: 1000
  arm_mount_rpy_deg: [0, 0, 0]
  control_rate_hz: 50
  hand_axes: [vx, vy, vz, wx, wy, wz]
  base:
    kind: holonomic
    footprint_radius_mm: 300
    wheel_radius_mm: 100
    track_mm: 500
    max_wheel_speed_rad_s: 8
    max_wheel_acceleration_rad_s2: 12
    max_speed_mm_s: 800
    max_yaw_rate_rad_s: 1.5
    max_acceleration_mm_s2: 1200
    max_yaw_acceleration_rad_s2: 3
    command_period_s: 0.02
    command_deadline_s: 0.04
    odometry_slip: 0
  laser:
    beams: 682
    fov_deg: 239.77
    range_min_mm: 20
    range_max_mm: 4095
    noise_sd_mm: 10
    rate_hz: 10
    mount_xy_yaw: [0, 0, 0]
  ves:
    platform: holonomic
    shoulder_base_mm: 340
    phi1:
      min: 1.7453292519943295
      max: 3.839724354387525
      rest: 2.2689280275926285
      sigma_f: 0.05235987755982988
      lambda_e: 10
      kappa_e: 40
      sigma_e: 0.03490658503988659
      lambda_m: 1
      sigma_m: 0.17453292519943295
      low: 1.9198621771937625
      high: 3.490658503988659
    l2:
      min: 580
      max: 700
      rest: 630
      sigma_f: 3
      lambda_e: 30
      kappa_e: 70
      sigma_e: 3
      lambda_m: 1
      sigma_m: 600
      low: 590
      high: 690
    phi3:
      min: 2.6179938779914944
      max: 4.71238898038469
      rest: 3.6651914291880923
      sigma_f: 0.05235987755982988
      lambda_e: 10
      kappa_e: 40
      sigma_e: 0.03490658503988659
      lambda_m: 1
      sigma_m: 0.17453292519943295
      low: 2.792526803190927
      high: 4.537856055185257
    ds:
      sectors: 31
      beta1: 45
      beta2_mm: 300
      robot_radius_mm: 300
      kappa: 1000
      d_mm: 300
      delta_theta_rad: 0.001
      range_cutoff_mm: 2000
    f2_high: 150
    max_speed_mm_s: 350
    max_yaw_rate_rad_s: 0.35
    max_acceleration_mm_s2: 600
    max_yaw_acceleration_rad_s2: 1
    scan_timeout_s: 0.3
    guard_margin_mm: 60
    stop_when_not_led: true
    max_reverse_mm_s: 100
  ground_obstacles: []
  human:
    path_mm:
    - [0, 0]
    - [1084.1790194602438, 0]
    speed_mm_s: 457.3231298372169
    start_s: 1
    hand_height_mm: 900
    stiffness_n_mm: 0.3
    damping_n_s_mm: 0.02
    max_force_n: 40
    release_distance_mm: 400
  objects: []
  admittance:
    axes: [vx, vy, vz]
    deadband_n: 1
    deadband_nm: 0.1
    gain_mm_s_per_n: 15
    gain_rad_s_per_nm: 0.2
    max_speed_mm_s: 400
    max_rate_rad_s: 0.3
    time_constant_s: 0.1
    force_axis: ''
    force_setpoint_n: 2
    force_gain_mm_s_per_n: 4
    force_max_speed_mm_s: 20
  ft_sensor:
    plate_mass_kg: 0.5
    plate_com_mm: [0, 0, 8]
    zero_rpy_deg: [0, 90, 0]
    tool_mass_kg: 0.65
    tool_com_mm: [18, -11, 65]
    offset: [0.8, -0.5, 1.2, 0.02, -0.015, 0.01]
    noise_force_n: 0.02
    noise_torque_nm: 0.001
    drift_force_n_sqrt_s: 0
    drift_torque_nm_sqrt_s: 0
    range_force_n: 200
    range_torque_nm: 10
    rate_hz: 100
  seed: 1
sim:
  rate_hz: 1000
  joint_state_rate_hz: 100
  controller_rate_hz: 100
  obstacle_rate_hz: 30
  task_rate_hz: 50
  odom_rate_hz: 50
expect:
  platform_collisions_driving:
    max: 0
  platform_faults:
    max: 0
  input_rejected_steps:
    max: 0
  joint_position_violations:
    max: 0
  ves_limit_steps_without_advice:
    max: 0
  final_platform_speed_mm_s:
    max: 5
  platform_travel_after_person_stopped_mm:
    max: 450  # this file predates human.stand_fade_s: the person goes on pulling after the stop and the platform comes to them (lag <= 300 mm, braking <= 102 mm)
