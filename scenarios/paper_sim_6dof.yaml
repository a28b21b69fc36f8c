# The paper's simulation (section IV): 6 DOF, all six moment features, from
# dT = [10, 10, 70] cm and dR = [20, 20, 30] deg. In the desired pose the camera is parallel to the
# target and turned 10 deg about its optical axis. The paper does not give Z* for the simulation;
# 0.8 m is the value of its experiments B1 and B2. This file is also the built-in default scenario
# (src/scenario/scenario_defaults.cc); a unit test keeps the two the same.
name: paper_sim_6dof
description: "Bakthavatchalam et al. ICRA 2013, simulation: 6 DOF, dT = [10, 10, 70] cm, dR = [20, 20, 30] deg"
scene: models/scene_plane.xml
# natural.png, not graffiti.png: with the generated graffiti texture the 6-DOF law diverges from
# this displacement (and from half of it); its sx, sy are too non-linear over the way. README,
# "The paper's experiments".
texture: textures/natural.png
camera:
  width: 640
  height: 480
  fovy_deg: 45
  rate_hz: 30
target:
  size_m: 0.4
desired:
  depth_m: 0.8
  rotation_deg: 10
initial:
  translation_m: [0.10, 0.10, 0.70]
  rotation_deg: [20, 20, 30]
servo:
  law: moments
  features: [xn, yn, an, sx, sy, alpha]
  dof: [vx, vy, vz, wx, wy, wz]
  # The paper's alpha (eq. 31, on a half turn); servo.moments.alpha's default is full_turn
  # (docs/alpha_full_turn.md).
  moments: {alpha: half_turn}
  max_iterations: 1500
  tolerance: 1.0e-6
output:
  frame_every: 10
