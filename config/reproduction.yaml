# What `make reproduce` (scripts/reproduce.py) runs to write docs/reproduction.md: for each figure
# of chapters 4-6, the dissertation's claim, the offline scenarios that reproduce it under each
# constant set, the metrics reported and why they differ. A run's controller section is built as
# set < scenario < run: a set brings constants, the scenario's own switches win (a baseline keeps
# its behaviours off), a run's `controller` changes one thing (the hard stage off, the filter off).
# Expectations are dropped: the generator reports numbers, it judges nothing.
sets:
  thesis:
    description: >-
      Table C.1's constants and the printed method with the errata applied: no hard stage, no
      closed-loop tracking term, the plain pseudo-inverse, no clearance stage, behaviours summed
      as Eq 4.1 sums them (Eq 4.6's centring term at full weight, no obstacle priority), K_off = 70,
      Eq 4.7's K_j4 = 0.2 for the obstacles' per-segment scaling too. K_s1 as a speed (0.3 rad/s:
      the errata; 1e-5 is negligible with lengths in mm). In mobile scenarios also Table C.1's
      dynamical system (κ = 200, D = 20 cm) without phri's person-stop and out-walked rules; the
      platform's braking guard has no switch and stays.
    controller:
      damped_pseudo_inverse: false
      hard_limits: {enabled: false}
      task: {tracking_gain_1_s: 0}
      clearance: {enabled: false}
      joint_limits: {k_j1: 0.4, k_j2: 0.05, k_j3_rad_s: 0.3, k_j4: 0.2, mid_range_weight: 1}
      singularity: {k_s1_rad_s: 0.3, k_s2: 0.2}
      obstacles: {k_off_mm: 70, k_r1: 2, k_r2_mm: 6, k_o3_rad_s: 0.3, k_o4: 0.2, priority: false}
      obstacle_filter: {k_f1_s: 3, k_f2: 0.1}
    # Chapter 6 (mobile scenarios): Table C.1's dynamical system (κ = 200, D = 20 cm; the rest of
    # the VES's constants are the table's already) and none of phri's additions that can be
    # switched off: the person-stop and out-walked rules. The platform's hard stage (its braking
    # guard) stays: it has no switch.
    platform:
      ves:
        ds: {kappa: 200, d_mm: 200}
        person_stop: {enabled: false}
        outwalked: {enabled: false}
  phri:
    description: >-
      phri's defaults (config/arm_control/default.yaml, docs/parameters.md): the hard stage, the
      clearance stage, the tracking term, the damped pseudo-inverse, obstacle priority, K_off = 200.
    controller: {}

figures:
  - figure: "4.4 A, B"
    plot: joint_velocities.png
    claim: >-
      "Without any behaviors, the arm crosses the singularity {θ2 = 0 ∧ θ3 = 90°} with spikes in
      joint velocities."
    runs:
      - {label: "the thesis's start q0", scenario: arm_fig4_4_baseline_pinv.yaml, sets: [thesis]}
      - {label: "q0 with θ1 = −0.145°", scenario: arm_fig4_4_baseline_pinv_crossing.yaml, sets: [thesis]}
    metrics: [peak_joint_velocity_deg_s, max_joint_acceleration_ratio, min_manipulability]
    differences: >-
      From the thesis's start phri's path misses the singularity by about 1° (the dissertation does
      not give its integration step or how its arm was started), so the spike is moderate. The
      closest start found whose path crosses it (bisection on θ1; the self-motion of q0's hand
      pose leaves θ6's limit first) shows the unbounded spike the figure shows; its height depends
      on how close the 10 ms steps come to the singular point.

  - figure: "4.4 D, E, F"
    plot: joint_velocities.png
    claim: >-
      "By using the singularities avoidance behavior, the manipulator passes the singularity
      successfully but Joint 5, θ5, exceeds its lower limit (−165°)."
    runs:
      - {label: singularity avoidance alone, scenario: arm_fig4_4_baseline_singularity.yaml, sets: [thesis, phri]}
    metrics: [peak_joint_velocity_deg_s, joint_position_violations, max_joint_position_excess_deg]
    differences: >-
      The same under both sets: the scenario itself turns off the hard stage, joint-limit
      avoidance and the tracking term, and the damped pseudo-inverse makes no difference on this
      path.

  - figure: "4.4 G, H, I"
    plot: joint_velocities.png
    claim: >-
      "The robotic arm overcomes the singularity successfully and also keeps its joints in their
      limits by integrating the two behaviors."
    runs:
      - {label: both behaviours, scenario: arm_fig4_4_both.yaml, sets: [thesis, phri]}
    metrics: [peak_joint_velocity_deg_s, max_joint_velocity_ratio, max_joint_acceleration_ratio, joint_position_violations, max_tracking_error_mm]
    differences: >-
      Under the thesis's set the joints stay inside their position limits, but nothing bounds the
      accelerations (no hard stage): the ratio is above 1 where phri's hard stage keeps it at 1.

  - figure: "4.8"
    plot: joint_velocities.png
    claim: >-
      The arm tracks the ellipse while avoiding an obstacle that appears at t = 10 s and vanishes
      at t = 20 s; without the dynamic filter the joint velocities jump when it appears and
      vanishes (Fig 4.8 D), with it they change smoothly (E).
    runs:
      - {label: with the filter, scenario: arm_fig4_8_ellipse_avoid.yaml, sets: [thesis, phri]}
      - {label: without the filter, scenario: arm_fig4_8_ellipse_no_filter.yaml, sets: [thesis, phri]}
      - label: with the filter, hard stage off
        scenario: arm_fig4_8_ellipse_avoid.yaml
        sets: [phri]
        controller: {hard_limits: {enabled: false}}
      - label: without the filter, hard stage off
        scenario: arm_fig4_8_ellipse_no_filter.yaml
        sets: [phri]
        controller: {hard_limits: {enabled: false}}
      - label: with the filter, distances to the infinite line (Eq 4.19-4.22 as printed)
        scenario: arm_fig4_8_ellipse_avoid.yaml
        sets: [thesis, phri]
        controller: {obstacles: {infinite_line: true}}
      - label: with the filter, Eq 4.32 as printed
        scenario: arm_fig4_8_ellipse_avoid.yaml
        sets: [thesis, phri]
        controller: {obstacles: {printed_eq_4_32: true}}
      - {label: no avoidance (baseline), scenario: arm_fig4_8_ellipse_baseline_no_avoidance.yaml, sets: [phri]}
    window_s: [9.5, 21]
    metrics: [min_obstacle_clearance_mm, max_joint_acceleration_ratio, window_max_joint_acceleration_ratio, peak_joint_velocity_deg_s, max_tracking_error_mm]
    differences: >-
      The obstacle is phri's own (the thesis's (300, −800, −100) mm never meets the arm: errata).
      With the hard stage on, the filter's effect is hidden: the hard stage clips every jump to the
      acceleration limits (ratio 1.00 with and without the filter); with it off the ratio shows
      what the filter does (the window excludes the start-up, where the behaviours' first step is
      the largest: `max_joint_acceleration_ratio`). Under the thesis's set the avoidance is
      negligible: Eq 4.7's K_j4 = 0.2 as the obstacles' per-segment scaling keeps gradients of
      about 1e-3 per rad at a few per cent of their speed, and the forearm passes through the
      obstacle as without avoidance. Measured beside this table (the thesis's set with one
      change): with phri's K_o4 = 0.001 and K_off = 70 the forearm still touches it (-3.8 mm at
      t = 15.1 s); with K_o4 = 0.001 and K_off = 200 it keeps 21.1 mm; phri's obstacle priority
      and clearance stage then keep 25.8 mm. Both sets use Fig 4.7's reading of Eq 4.32 and the
      distance to each part itself; the thesis's own definitions are the two runs that name them.
      As printed, Eq 4.32's modifier is about 0 unless the obstacle is deep inside a link
      (exp(70/6) ≈ 1e5 at contact), so the avoidance is gone; what keeps phri's run clear then is
      its clearance stage, at the cost of the hand's path (the task yields). Distances to the
      infinite line let the upper arm's line "see" the obstacle past the elbow: phri's run keeps
      its clearance with faster joints.

  - figure: "4.9"
    plot: joint_positions.png
    claim: Tracking a mobile target while avoiding an obstacle that appears suddenly.
    runs:
      - {label: tracking a moving target, scenario: arm_track_moving_target.yaml, sets: [thesis, phri]}
    metrics: [final_target_distance_mm, min_obstacle_clearance_mm, max_joint_velocity_ratio, joint_position_violations]
    differences: >-
      The tracking part offline; the grasp and drop run live (`live_track_grasp_drop`, issue 17).

  - figure: "4.10"
    plot: joint_velocities.png
    claim: >-
      Drawing an ellipse on a paper sheet by controlling the end effector's velocity: with no
      obstacle (A), and the same ellipse kept while the arm avoids an obstacle (B, C).
    runs:
      - {label: "A: no obstacle", scenario: arm_fig4_8_ellipse_no_obstacle.yaml, sets: [thesis, phri]}
      - {label: "B, C: the obstacle", scenario: arm_fig4_8_ellipse_avoid.yaml, sets: [thesis, phri]}
    metrics: [max_tracking_error_mm, rms_tracking_error_mm, min_obstacle_clearance_mm, max_joint_velocity_ratio]
    differences: >-
      The drawing's path is Fig 4.8's ellipse (Eq 4.33), without the pen's contact (the contact
      with a force setpoint is Fig 5.3-5.5's row, and live `live_fragile_drawing`). The ellipse is
      kept under both sets; only phri's avoids the obstacle (Fig 4.8's row says why).

  - figure: "5.2"
    claim: >-
      The interpolation function of degree 4 in roll and pitch, fitted over samples at
      α = −π, −1.2, 0, 1, π and β = −π/2, −π/6, 0, π/4, π/2, compensates the z force component over
      the orientations.
    runs:
      - {label: "4 × 4 over the thesis's 5 × 5", scenario: arm_fig5_2_grid_5x5_quartic.yaml, sets: [phri]}
      - label: "4 × 4 over a uniform 9 × 7"
        scenario: arm_fig5_2_grid_5x5_quartic.yaml
        sets: [phri]
        contact: {grid: [9, 7], grid_roll_deg: [], grid_pitch_deg: []}
      - label: "6 × 4 over a uniform 9 × 7 (phri's default)"
        scenario: arm_fig5_2_grid_5x5_quartic.yaml
        sets: [phri]
        contact: {degree: [6, 4], grid: [9, 7], grid_roll_deg: [], grid_pitch_deg: []}
    metrics: [force_residual_max_n, force_offgrid_max_n, torque_residual_max_nm, torque_offgrid_max_nm]
    differences: >-
      On phri-sim's sensor (its errors trigonometric in the angles), the 4 × 4 model has as many
      coefficients as the thesis's grid has samples: it interpolates them exactly and swings
      between them (the largest error off the samples is the table's second column). Fitted by
      least squares over a uniform 9 × 7 grid the same model stays close everywhere, and degree 6
      in roll closer still (docs/thesis-notes.md, chapter 5). The thesis's FCT50 readings are not
      available, so its curve is not compared point by point. One set: the fit and its errors do
      not involve the arm's controller, which is all the thesis's set changes in an arm scenario.

  - figure: "5.3-5.5"
    plot: contact_force.png
    claim: >-
      Drawing on a fragile sheet: with the compensation the force stays at the setpoint; without
      it the force drifts as the end effector's orientation changes (Fig 5.5 B).
    runs:
      - {label: "fragile surface, not zeroed", scenario: arm_fig5_5_fragile_surface.yaml, sets: [thesis, phri]}
      - {label: "zeroed, the hand tilting", scenario: arm_fig5_4_zeroed_tilting.yaml, sets: [thesis, phri]}
      - {label: "zeroed, the hand level", scenario: arm_fig5_4_zeroed_level.yaml, sets: [thesis, phri]}
    metrics: [contact_force_min_n, contact_force_max_n, uncompensated_contact_force_min_n, uncompensated_contact_force_max_n, max_tilt_deg]
    differences: >-
      The band is 2 N ± 1 N. Not zeroed, the uncompensated reading is off even while level; zeroed
      at the start pose before the contact, it reads right while the hand stays level (the level
      run holds the tool axis, on a half-size ellipse the arm can follow so) and wrong once it
      tilts, as the thesis's uncompensated run; the compensated force stays in the band in all
      three, under both sets. Under the thesis's set the tool turns less on the full ellipse (73°
      against 130°: without the tracking term and the hard stage the nullspace behaviours move
      the wrist differently), so its uncompensated force strays less (4.1-9.7 N zeroed against
      3.3-19.5 N).

  - figure: "5.6"
    plot: joint_velocities.png
    claim: The robot reacts sensitively to a person's forces on its hand.
    runs:
      - {label: level hand, scenario: arm_fig5_6_human_pull.yaml, sets: [thesis, phri]}
      - {label: tilted hand, scenario: arm_fig5_6_human_pull_tilted.yaml, sets: [thesis, phri]}
    metrics: [max_tracking_error_mm, max_joint_velocity_ratio, joint_position_violations]
    differences: >-
      Both sets follow the pull within joint limits; the thesis's, without the closed-loop
      tracking term, lets the hand drift about 1 mm from the path the admittance commands (phri's
      0.05-0.06 mm).

  - figure: "6.6"
    plot: top_view.png
    claim: >-
      "A high stiffness makes the mobile platform to respond quickly for supporting the
      manipulator (A, B, C) while a low stiffness allows the mobile platform loosed" (D, E, F): φ1
      and L2 stay close to their rest values (130°, 630 mm) with a stiff VES.
    runs:
      - {label: "the default stiffness (λ_e1 10, λ_e2 30)", scenario: mobile_walk_straight.yaml, sets: [phri]}
      - label: "stiff (λ_e1 50, λ_e2 150)"
        scenario: mobile_walk_straight.yaml
        sets: [phri]
        platform:
          ves:
            phi1: {min: 1.7453292519943295, max: 3.839724354387525, rest: 2.2689280275926285, sigma_f: 0.05235987755982988,
                   lambda_e: 50, kappa_e: 40, sigma_e: 0.03490658503988659, lambda_m: 1, sigma_m: 0.17453292519943295,
                   low: 1.9198621771937625, high: 3.490658503988659}
            l2: {min: 580, max: 700, rest: 630, sigma_f: 3, lambda_e: 150, kappa_e: 70, sigma_e: 3, lambda_m: 1, sigma_m: 600, low: 590, high: 690}
      - label: "soft (λ_e1 2, λ_e2 6)"
        scenario: mobile_walk_straight.yaml
        sets: [phri]
        platform:
          ves:
            phi1: {min: 1.7453292519943295, max: 3.839724354387525, rest: 2.2689280275926285, sigma_f: 0.05235987755982988,
                   lambda_e: 2, kappa_e: 40, sigma_e: 0.03490658503988659, lambda_m: 1, sigma_m: 0.17453292519943295,
                   low: 1.9198621771937625, high: 3.490658503988659}
            l2: {min: 580, max: 700, rest: 630, sigma_f: 3, lambda_e: 6, kappa_e: 70, sigma_e: 3, lambda_m: 1, sigma_m: 600, low: 590, high: 690}
    metrics: [min_phi1_deg, max_phi1_deg, min_l2_mm, max_l2_mm, hand_disturbance_rms_mm_s]
    differences: >-
      A walk at 250 mm/s, only the base stiffness λ_e changed (the limit terms κ_e as Table C.1);
      the angles in radians because the schema's φ1 block is complete or absent. The thesis shows
      it in pictures; here the stiff VES keeps L2 within 627-669 mm where the soft one lets it
      reach 616-696 mm, and the soft one disturbs the hand more.

  - figure: "6.7"
    plot: top_view.png
    claim: The VES brings the mobile manipulator from its compact configuration to the ready one without high accelerations.
    runs:
      - {label: compact to ready, scenario: mobile_compact_recovery.yaml, sets: [thesis, phri]}
    metrics: [final_phi1_deg, final_l2_mm, max_platform_speed_mm_s, max_joint_acceleration_ratio, platform_collisions]
    differences: >-
      Both sets reach the ready pose; under the thesis's set the arm has no hard stage, and its
      joint accelerations go past their limits (the VES keeps the platform's, as the figure says).

  - figure: "6.10"
    plot: joint_positions.png
    claim: >-
      "When an obstacle appears below the robotic arm (A), the arm is lifted up (B). When an
      obstacle appears above the arm (C), the robot keeps lowering its arm when the obstacle
      approaches the arm (D)", the end effector doing its transportation task without disturbance.
    runs:
      - {label: below then above, scenario: arm_fig6_10_obstacles_below_and_above.yaml, sets: [thesis, phri]}
    metrics: [min_obstacle_clearance_mm, max_tracking_error_mm, max_joint_velocity_ratio, max_joint_acceleration_ratio]
    differences: >-
      Offline, the arm alone with the hand moving on at 5 mm/s (the platform's part of the
      transport is not simulated here). Under phri's set the elbow rises about 120 mm and is then
      lowered about 270 mm (the scenario file's measurement) with no contact; under the thesis's
      set the avoidance is as weak as in Fig 4.8's row (the joints at 8 % of their speed limits)
      and the obstacles come within 10 mm of the links.

  - figure: "6.11-6.12"
    plot: top_view.png
    claim: The mobile manipulator passes obstacles while a person leads it by the hand.
    runs:
      - {label: walk, scenario: mobile_walk_straight.yaml, sets: [thesis, phri]}
      - {label: narrow passage, scenario: mobile_narrow_passage.yaml, sets: [thesis, phri]}
    metrics: [min_platform_clearance_mm, min_obstacle_clearance_mm, platform_collisions, ves_limit_violations, hand_disturbance_rms_mm_s]
    differences: >-
      The narrow passage does not end as in Fig 6.12 under either set: the platform's braking guard
      stops it and the advice asks the person to move (the jam recovery of the safety issue is
      open). The hand's disturbance differs widely (phri's larger while the guard holds the
      platform and the person keeps leading); not analysed here.

  - figure: "6.13"
    plot: top_view.png
    claim: The passage on the right is too small; the robot knows its limits and says "Move to my right".
    runs:
      - {label: move right, scenario: mobile_fig6_13_move_right.yaml, sets: [thesis, phri]}
    metrics: [first_direction_advice_s, said_move_right, passed_s, min_platform_clearance_mm, platform_collisions]
    differences: >-
      Under the thesis's set the advice comes later and the robot has not passed by the end of the
      run; under phri's it passes after the simulated person steps aside. The sets differ here in
      κ and D (a weaker, shorter repulsion in the thesis's), the person-stop and out-walked rules
      and the arm's stages; which of them makes the difference is not isolated yet.

  - figure: "6.14"
    plot: top_view.png
    claim: The passage on the left is too small and the obstacle long; the arm opens and stretches and the robot says "Move to my left", then passes.
    runs:
      - {label: move left, scenario: mobile_fig6_14_move_left.yaml, sets: [thesis, phri]}
    metrics: [first_direction_advice_s, said_move_left, max_phi1_deg, passed_s, min_platform_clearance_mm, platform_collisions]
    differences: >-
      Both sets give the advice at the same moment (Eq 6.28 holds about 32 s in); under the thesis's
      set the arm opens on past the VES's 220° limit of φ1 and the robot has not passed by the end of
      the run; under phri's it passes after the simulated person steps left. As for Fig 6.13, which
      of the sets' differences (κ and D of the repulsion, the person-stop rules, the arm's stages)
      decides it is not isolated. The geometry is phri's (the dissertation gives none): found by a
      search of 27 variants of the person's speed, the gap's offset and the left boxes' length, 13
      of which pass (docs/supervisor.md).

  - figure: "6.15 A, B, C"
    plot: top_view.png
    claim: The robot tells the person to adjust (pulling too hard, pushing too hard, moving too fast).
    runs:
      - {label: "A: pull hard", scenario: mobile_fig6_15a_pull_hard.yaml, sets: [thesis, phri]}
      - {label: "B: push hard", scenario: mobile_fig6_15b_push_hard.yaml, sets: [thesis, phri]}
      - {label: "C: too fast", scenario: mobile_fig6_15c_too_fast.yaml, sets: [thesis, phri]}
    metrics: [said_pull_hard, said_push_hard, said_too_fast, platform_collisions]

  - figure: "6.17"
    plot: top_view.png
    claim: >-
      The person leads the robot to the object (the robot tells them to move to its left round a
      long obstacle), lowers its hand at the object; the robot grasps the handle, lifts it, carries
      it with the person round the obstacles and releases it when the person lowers the load.
    runs:
      - {label: joint transportation, scenario: mobile_fig6_17_joint_transportation.yaml, sets: [thesis, phri]}
    metrics: [said_move_left, said_proceed, passed_s, object_lifted_s, object_released_s, object_to_destination_mm, transport_done, platform_collisions]
    differences: >-
      The scenario is phri's (the dissertation shows the sequence, not its geometry): Fig 6.14's
      boxes on the way to the object, then a carry of 1 m past a bin; the other pedestrian of
      Fig 6.17-G/Q and the obstacle above the arm are not in it. Eq 6.28's φ1,high is 196° here,
      4° inside the VES's 200° (docs/supervisor.md). Under the thesis's set the robot does not
      pass the boxes by the end of the run (as in Fig 6.14), so it never reaches the object; under
      phri's the whole sequence runs. The sequence is the supervisor's joint_transportation task,
      played offline by the mobile runner and live by phri-supervisor (LiveTransport).

  - figure: "6.19-6.20"
    plot: top_view.png
    claim: >-
      "Whenever the end effector moves forward, the angle φ3 converges to a value in the middle of
      its range regardless of whether φ3 is near its upper limit (C) or lower limit (E)."
    runs:
      - {label: "C: φ3 starts at 260°", scenario: mobile_fig6_19_phi3_high.yaml, sets: [thesis, phri]}
      - {label: "E: φ3 starts at 160°", scenario: mobile_fig6_19_phi3_low.yaml, sets: [thesis, phri]}
    metrics: [min_phi3_deg, max_phi3_deg, final_phi3_deg, ves_limit_violations, platform_collisions]
    differences: >-
      A straight 2.5 m walk on a differential platform (whose VES does not control φ3, range
      150-270°), the arm started with joint 6 at −80° or 20° in the default pose.

  - figure: "6.22"
    plot: top_view.png
    claim: A 7-DOF arm on a holonomic platform passes obstacles through the VES.
    runs:
      - {label: passage left, scenario: mobile_holonomic_passage_left.yaml, sets: [thesis, phri]}
      - {label: passage right, scenario: mobile_holonomic_passage_right.yaml, sets: [thesis, phri]}
    metrics: [min_platform_clearance_mm, platform_collisions, ves_limit_violations, hand_disturbance_rms_mm_s]

  - figure: "6.24"
    plot: top_view.png
    claim: An 11-DOF arm on a nonholonomic platform passes obstacles through the VES.
    runs:
      - {label: passage left, scenario: mobile_chain11_passage_left.yaml, sets: [thesis, phri]}
      - {label: passage right, scenario: mobile_chain11_passage_right.yaml, sets: [thesis, phri]}
    metrics: [min_platform_clearance_mm, platform_collisions, ves_limit_violations, hand_disturbance_rms_mm_s]

  - figure: "6.25"
    plot: top_view.png
    claim: An 11-DOF arm on a holonomic platform passes obstacles through the VES.
    runs:
      - {label: passage left, scenario: mobile_fig6_25_chain11_holonomic_left.yaml, sets: [thesis, phri]}
      - {label: passage right, scenario: mobile_fig6_25_chain11_holonomic_right.yaml, sets: [thesis, phri]}
    metrics: [min_platform_clearance_mm, platform_collisions, ves_limit_violations, hand_disturbance_rms_mm_s, max_platform_x_mm]
    differences: >-
      phri's own 11-DOF chain (the thesis gives none), the hand's orientation held while led as
      in the 7-DOF holonomic passages (Fig 6.22).
