# Fresh random poses of the kind the moments law failed from on the gantry (|dT| 100-300 mm,
# |dR| 15-45 deg, the target never brought closer than Z*), for the comparison with ViSP's own
# closed loop from the same poses (docs/stop_rules.md, "The ViSP reference"): pmvs's moments law
# with full-turn alpha on the free camera at 25 Hz (ViSP's 40 ms sampling), its twist saturated as
# vpSimulatorCamera saturates it (1 m/s, 90 deg/s; docs/robot_models.md), then
#   scripts/visp-reference runs/vr/results.csv runs/vr/visp.csv --rate 25
name: visp_reference
description: "moments law on the free camera from 100 fresh far poses, to compare with ViSP's closed loop"
base: scenarios/paper_sim_6dof.yaml
set:
  - texture=textures/natural.png
  - camera.width=320
  - camera.height=240
  - camera.rate_hz=25
  - robot.model=free_camera
  - robot.max_linear_speed=1
  - robot.max_angular_speed=1.5707963
  - servo.moments.alpha=full_turn
sampler:
  kind: random
  shells: 1
  per_shell: 100
  seed: 2026
  translation_m: [0.1, 0.3]
  rotation_deg: [15.0, 45.0]
  farther_only: true
laws: [moments]
# full_turn: alpha's signs judged on dimensionless moments; full_turn_visp: on the moments against
# ViSP 3.5's fixed 1e-6, as ViSP's own loop judges them (docs/alpha_full_turn.md).
variants:
  - name: full_turn
  - name: full_turn_visp
    set: [servo.moments.alpha=full_turn_visp]
success:
  translation_mm: 1.0
  rotation_deg: 0.1
max_iterations: 1500
