# Robustness suite (docs/robustness.md): a 6 cm dark box crosses the view 0.45 m above the target between 0.5 s and 2.5 s
# Base: 6 DOF from dT = [0.05, -0.04, 0.15] m, dR = [5, -5, 15] deg, natural.png, 320 x 240.
name: rob_occluder_pass
description: "a 6 cm dark box crosses the view 0.45 m above the target between 0.5 s and 2.5 s"
scene: models/scene_plane.xml
texture: textures/natural.png
camera:
  width: 320
  height: 240
  fovy_deg: 45
  rate_hz: 30
target:
  size_m: 0.4
desired:
  depth_m: 0.8
  rotation_deg: 0
initial:
  translation_m: [0.05, -0.04, 0.15]
  rotation_deg: [5, -5, 15]
servo:
  law: moments
  features: [xn, yn, an, sx, sy, alpha]
  dof: [vx, vy, vz, wx, wy, wz]
  moments: {gain: 1.0}
  weighted: {gain: 1.0}  # for scripts/robustness --law weighted_moments
  max_iterations: 900
  tolerance: 1.0e-6
output:
  frame_every: 0
perturbations:
  occluders:
    - shape: box
      size: [0.03, 0.03, 0.01]
      rgba: [0.1, 0.1, 0.1, 1]
      path:
        - {t_s: 0.5, position_m: [-0.7, 0.0, 0.45]}
        - {t_s: 2.5, position_m: [0.7, 0.0, 0.45]}
