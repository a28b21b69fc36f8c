# The target crosses the image border (docs/weighted_moments.md). natural.png, 1.0 m wide, seen from
# Z* = 0.6 m, fills more than the 45 deg view even at the desired pose, and the initial offset
# pushes a large part of its texture out of the image. The unweighted moments (law moments) break
# the constant-border assumption of eq. (29); the weighted moments (law weighted_moments, w = exp(-K
# r^4), K automatic) do not need it. docs/weighted_moments.md has both runs.
name: border_crossing
description: "target larger than the view, 1.0 m at Z* = 0.6 m, partly outside the image: weighted vs unweighted moments"
scene: models/scene_plane.xml
texture: textures/natural.png
camera:
  width: 640
  height: 480
  fovy_deg: 45
  rate_hz: 30
target:
  size_m: 1.0
desired:
  depth_m: 0.6
  rotation_deg: 10
initial:
  translation_m: [0.02, 0.01, 0.02]
  rotation_deg: [1, -1, 3]
servo:
  law: weighted_moments
  features: [xn, yn, an, sx, sy, alpha]
  dof: [vx, vy, vz, wx, wy, wz]
  moments: {gain: 1.0}
  max_iterations: 600
  tolerance: 1.0e-6
  weighted:
    gain: 1.0
    K: 0  # automatic: ln(1e5) / r_in^4 (w <= 1e-5 on the whole border)
output:
  frame_every: 10
