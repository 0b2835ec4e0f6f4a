# Issue 17: a long walk for the emergency-stop trials (tests/integration/test_estop.cpp): the person
# leads the robot three times around an oval track in an empty hall (left turns, 150 mm/s, about
# 3.5 minutes), so that a stop at any moment catches the robot moving.
name: live_estop_walk
description: three laps of an oval track (3 m straights, 1.2 m radius), led by the hand at 150 mm/s in an empty hall
robot: ../robots/aros.yaml
dt_s: 0.01
duration_s: 200
initial: {q_deg: [-20, -50, 0, -70, 0, -30, 0]}
platform:
  start: {x_mm: 0, y_mm: 0, yaw_deg: 0}
  ground_obstacles:
    - {name: hall_south, shape: wall, from_mm: [-3000, -2500], to_mm: [7000, -2500], thickness_mm: 100}
    - {name: hall_north, shape: wall, from_mm: [-3000, 5500], to_mm: [7000, 5500], thickness_mm: 100}
  human:
    path_mm: [[0, 0], [1000, 0], [2000, 0], [3000, 0], [3459, 91], [3849, 351], [4109, 741], [4200, 1200], [4109, 1659], [3849, 2049], [3459, 2309], [3000, 2400], [2000, 2400], [1000, 2400], [0, 2400], [-459, 2309], [-849, 2049], [-1109, 1659], [-1200, 1200], [-1109, 741], [-849, 351], [-459, 91], [0, 0], [1000, 0], [2000, 0], [3000, 0], [3459, 91], [3849, 351], [4109, 741], [4200, 1200], [4109, 1659], [3849, 2049], [3459, 2309], [3000, 2400], [2000, 2400], [1000, 2400], [0, 2400], [-459, 2309], [-849, 2049], [-1109, 1659], [-1200, 1200], [-1109, 741], [-849, 351], [-459, 91], [0, 0], [1000, 0], [2000, 0], [3000, 0], [3459, 91], [3849, 351], [4109, 741], [4200, 1200], [4109, 1659], [3849, 2049], [3459, 2309], [3000, 2400], [2000, 2400], [1000, 2400], [0, 2400], [-459, 2309], [-849, 2049], [-1109, 1659], [-1200, 1200], [-1109, 741], [-849, 351], [-459, 91], [0, 0]]
    speed_mm_s: 150
    start_s: 1
    stiffness_n_mm: 0.3
    damping_n_s_mm: 0.02
    # After a reset the arm holds until the task is started again (seconds of CLI calls): the
    # person waits for the robot instead of walking off and letting go of its hand (without this,
    # from the second trial of a run on the person had gone and the robot stood still at the raise).
    reacts_to_advice: {wait_lag_mm: 300}
  admittance: {gain_mm_s_per_n: 15, max_speed_mm_s: 400, time_constant_s: 0.1}
expect:
  platform_collisions: {max: 0}
  max_hand_lag_mm: {max: 399}
  ves_limit_violations: {max: 0}
