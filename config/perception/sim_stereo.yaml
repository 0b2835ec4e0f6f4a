%YAML:1.0
---
# The simulator's stereo head (phri-sim renders through it): VGA, 50 deg horizontal field of view,
# 150 mm baseline, mild barrel distortion. A robot's own comes from `phri calibrate stereo`.
image_width: 640
image_height: 480
K1: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 686.2422145630587, 0.0, 319.5, 0.0, 686.2422145630587, 239.5, 0.0, 0.0, 1.0 ]
D1: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ -0.08, 0.015, 0.0, 0.0, 0.0 ]
K2: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 686.2422145630587, 0.0, 319.5, 0.0, 686.2422145630587, 239.5, 0.0, 0.0, 1.0 ]
D2: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ -0.08, 0.015, 0.0, 0.0, 0.0 ]
R: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0 ]
T: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ -150.0, 0.0, 0.0 ]
reprojection_error_px: 0.
