# The paper's experiment B2: 6 DOF from a pose that is not parallel to the target,
# dT = [10.23, 42.76, 10] cm, dR = [25, 15, 12] deg, lambda = 0.7, Z* = 0.8 m. Reported final error:
# [0.66, -1.42, 0.16] mm and [-0.13, -0.06, 0.002] deg.
name: paper_b2_6dof
description: "Bakthavatchalam et al. ICRA 2013, experiment B2: 6 DOF, dT = [10.23, 42.76, 10] cm, dR = [25, 15, 12] deg"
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
  translation_m: [0.1023, 0.4276, 0.10]
  rotation_deg: [25, 15, 12]
servo:
  law: moments
  features: [xn, yn, an, sx, sy, alpha]
  dof: [vx, vy, vz, wx, wy, wz]
  gain: 0.7
  interaction: desired
  max_iterations: 1500
  tolerance: 1.0e-6
