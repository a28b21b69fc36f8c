# ViSP's own photometric servoing example (example/servo-afma6/photometricVisualServoing.cpp,
# Collewet & Marchand 2011), reproduced on the simulated gantry: 320x240, px = py = 870, desired
# depth 1 m, start at (0, 0, 1.2 m) with theta-u = (15, -5, 20) deg, lambda = 30, and
# mu = 0.01 then 1e-4 after 90 iterations. ViSP's example applies each velocity for 40 ms, so the
# camera runs at 25 Hz. The target is unlit (models/scene_unlit.xml: emissive material, dark
# lights), so that image intensities equal the texture's, as in ViSP's image simulator. The
# texture is the project's Klimt-like broad-spectrum one, large enough to fill the view.
# theta-u (15, -5, 20) deg is R = Rx(15.571) Ry(-2.262) Rz(20.436) deg in the Rxyz convention.
name: visp_photometric_example
description: "ViSP photometricVisualServoing example: luminance, 320x240, px=py=870, Z=1 m"
scene: models/scene_unlit.xml
texture: textures/natural.png
camera:
  width: 320
  height: 240
  fovy_deg: 15.706626603956439  # fy = (240/2) / tan(fovy/2) = 870
  rate_hz: 25
target:
  size_m: 0.6
desired:
  depth_m: 1.0
  rotation_deg: 0
initial:
  translation_m: [0, 0, 0.2]
  rotation_deg: [15.571190, -2.262132, 20.436442]
servo:
  law: luminance
  # The stop windows count the luminance law's own time constant, servo.luminance.time_constant_s
  # (2 s; docs/stop_rules.md, "Each law's time constant"); its lambda, ViSP's 30, is
  # servo.luminance.gain.
  max_iterations: 600
  # The LM law with lambda = 30 at 25 Hz settles into a limit cycle of ~0.01 mm on the lagging
  # gantry: RMS intensity error 1.2e-4..2.6e-4, camera speed ~2e-4. Converged is judged there.
  still_velocity: 1.0e-3
  luminance:
    gain: 30
    tolerance: 3.0e-4
    border_px: 10
    mu_initial: 0.01
    mu_final: 1.0e-4
    switch_iteration: 90
    method: levenberg_marquardt
output:
  frame_every: 20
