# phri-perception: colour classes (OpenCV 8-bit HSV, hue 0..179; hue_min > hue_max wraps through 0),
# stereo matching, tracking and the neck. docs/parameter-reference.md lists every field with its default.
calibration: sim_stereo.yaml
rate_hz: 30
morphology_px: 3
classes:
  - {name: target, role: target, hue_min: 105, hue_max: 130}      # blue: the object to grasp (section 4.5)
  - {name: obstacle, role: obstacle, hue_min: 22, hue_max: 35}    # yellow (Fig 6.17-F)
  - {name: person, role: person, hue_min: 172, hue_max: 8}        # a red T-shirt (Fig 6.17-G)
  - {name: handle, role: handle, hue_min: 50, hue_max: 75}        # the green handle (Fig 6.17-J)
matching:
  max_row_difference_px: 4
  max_area_ratio: 1.6
  min_depth_mm: 200
  max_depth_mm: 4000
  long_ratio: 2.0
tracking:
  gate_mm: 120
  confirm_frames: 2
  persistence_s: 0.25
  process_noise_mm_s2: 3000
  measurement_noise_mm: 8
neck:
  pan_axis_in_base_mm: [0, 250, 450]
  tilt_above_pan_mm: 80
  camera_in_tilt_mm: [40, 60, 30]
  pan_min_deg: -150
  pan_max_deg: 150
  tilt_min_deg: -30
  tilt_max_deg: 60
  max_speed_deg_s: 90
look_at: target
rest_gaze_mm: [500, -400, -400]   # where the neck looks with no look_at track ({0}, mm)
source: {kind: simulator}          # simulator | v4l2 (left_device, right_device) | files (folder, loop)
