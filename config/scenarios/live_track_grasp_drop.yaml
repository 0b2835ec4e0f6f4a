# Track, grasp and drop a moving target (section 4.5, Fig 4.9), live: phri-sim moves the object's
# handle on a circle at 50 mm/s and asks phri-supervisor for track_grasp_drop; the supervisor opens
# the BH8, aims the arm's target tracking ahead of the object (lead_s), closes the hand when it is
# within tolerance_mm, lifts the object, carries it to the goal, lowers it and opens the hand.
# The grasped object moves with the hand and weighs on the wrist sensor.
name: live_track_grasp_drop
description: a handle moving at 50 mm/s grasped within 20 mm, carried and dropped at the goal
robot: ../robots/aros.yaml
dt_s: 0.01
duration_s: 12
link_radius_mm: 40
initial:
  hand: {position_mm: [500, -400, -400], rpy_deg: [180, 0, 0], psi_deg: 0}
task:
  mode: target_tracking
  # 120 mm x 0.4167 rad/s = 50 mm/s
  target: {start_mm: [620, -560, -380], circle_radius_mm: 120, circle_omega_rad_s: 0.4167}
  supervisor:
    task: track_grasp_drop
    parameters: {tolerance_mm: 20, goal_x_mm: 450, goal_y_mm: -250, goal_z_mm: -380, lift_mm: 100, lead_s: 0.5}
controller:
  task: {target_gain_1_s: 2.0, target_max_speed_mm_s: 150}
grasp:
  object_diameter_mm: 40
  object_mass_kg: 0.3
  capture_mm: 25
sim:
  ft_sensor: {}
