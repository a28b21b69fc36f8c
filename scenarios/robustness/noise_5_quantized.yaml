# Robustness suite (docs/robustness.md): noise sigma = 5 then 8-bit quantisation (clipping at 0 biases the dark background)
# Base: 6 DOF from dT = [0.05, -0.04, 0.15] m, dR = [5, -5, 15] deg, natural.png, 320 x 240.
name: rob_noise_5_quantized
description: "noise sigma = 5 then 8-bit quantisation (clipping at 0 biases the dark background)"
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
  sensor: {noise_sigma: 5, quantize: true, seed: 7}
