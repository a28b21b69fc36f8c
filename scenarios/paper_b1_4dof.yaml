# The paper's experiment B1: 4 DOF (vx, vy, vz, wz) with the features (xn, yn, an, alpha), from
# dM = [-10 cm, 8 cm, -25 cm, 35 deg], lambda = 0.2, Z* = 0.8 m. Reported final error:
# [-1.17, -4.52, -1.31] mm and 0.09 deg.
name: paper_b1_4dof
description: "Bakthavatchalam et al. ICRA 2013, experiment B1: 4 DOF, dM = [-10 cm, 8 cm, -25 cm, 35 deg]"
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
  # The paper's alpha (eq. 31, on a half turn); servo.moments.alpha's default is full_turn
  # (docs/alpha_full_turn.md). The paper's lambda for the moment laws, weighted_moments's too.
  moments: {alpha: half_turn, gain: 0.2}
  weighted: {gain: 0.2}
  max_iterations: 3000  # lambda = 0.2 is slow: |e| falls by e^-0.2 per simulated second
  tolerance: 1.0e-6
# In B1 the lighting of the desired image differs from the run's, and part of the texture is
# occluded at the start. This file runs unperturbed; scenarios/robustness/b1_combo.yaml is B1 with
# both perturbations (docs/robustness.md).
perturbations: {}
