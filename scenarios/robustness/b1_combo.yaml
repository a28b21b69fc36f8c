# Robustness suite: the paper's experiment B1 with its perturbations. 4 DOF (vx vy vz wz), features
# xn yn an alpha, dM = [-10 cm, 8 cm, -25 cm, 35 deg], lambda = 0.2, Z* = 0.8 m. The desired image is
# taught under other lighting than the run's (key light brighter, fill dimmer), and a dark card lies
# over part of the target at the start, then slides off between 1 s and 3 s.
name: rob_b1_combo
description: "paper B1 with teach lighting != run lighting and an occlusion at the start"
scene: models/scene_plane.xml
texture: textures/graffiti.png
camera:
  width: 640
  height: 480
  fovy_deg: 45
  rate_hz: 30
target:
  size_m: 0.4
desired:
  depth_m: 0.8
  rotation_deg: 0
initial:
  translation_m: [-0.10, 0.08, -0.25]
  rotation_deg: [0, 0, 35]
servo:
  law: moments
  features: [xn, yn, an, alpha]
  dof: [vx, vy, vz, wz]
  moments: {gain: 0.2}
  weighted: {gain: 0.2}  # for scripts/robustness --law weighted_moments
  max_iterations: 2400
  tolerance: 1.0e-6
output:
  frame_every: 0
perturbations:
  teach_lighting:
    - {light: key, diffuse: 0.75}
    - {light: fill, diffuse: 1.3}
  occluders:
    - shape: box
      size: [0.06, 0.05, 0.002]
      rgba: [0.05, 0.05, 0.05, 1]
      path:
        - {t_s: 1.0, position_m: [0.08, 0.06, 0.004]}
        - {t_s: 3.0, position_m: [0.8, 0.06, 0.004]}
