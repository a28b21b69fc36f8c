# The paper's experiment B2: 6 DOF from a pose that is not parallel to the target,
# dT = [10.23, 42.76, 10] cm, dR = [25, 15, 12] deg, lambda = 0.7, Z* = 0.8 m. Reported final error:
# [0.66, -1.42, 0.16] mm and [-0.13, -0.06, 0.002] deg.
name: paper_b2_6dof
description: "Bakthavatchalam et al. ICRA 2013, experiment B2: 6 DOF, dT = [10.23, 42.76, 10] cm, dR = [25, 15, 12] deg"
scene: models/scene_plane.xml
texture: textures/natural.png  # graffiti.png diverges in 6 DOF (see paper_sim_6dof.yaml)
camera:
  width: 640
  height: 480
  # Under the documented pose convention the B2 start puts the target's centre out of a 45 deg
  # view. fovy 60 deg and a 0.3 m target (changed instead of the displacement, as the brief says)
  # bring it in, but its lower edge still lies outside the image for the first ~17 frames
  # (0.6 s), which the log flags (border_touch). With fovy >= 69 deg the whole target is in view,
  # and the law with L at the desired pose then diverges; with servo.interaction=mean it reaches
  # 0.34 mm / 0.03 deg in 1500 frames. README, "The paper's experiments".
  fovy_deg: 60
  rate_hz: 30
target:
  size_m: 0.3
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
  # The paper's alpha (eq. 31, on a half turn); servo.moments.alpha's default is full_turn
  # (docs/alpha_full_turn.md). The paper's lambda for the moment laws, weighted_moments's too.
  moments: {alpha: half_turn, gain: 0.7}
  weighted: {gain: 0.7}
  max_iterations: 1500
  tolerance: 1.0e-6
