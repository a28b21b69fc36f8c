# Rotations about the optical axis alone (the camera at t*, turned by 100, 150 and 170 degrees
# either way), for half- and full-turn alpha on both robot models (docs/alpha_full_turn.md):
# half-turn alpha reads a turn of more than 90 degrees as its complement the other way round.
# 6 poses x 4 variants = 24 runs, a minute or two with --jobs 2.
name: optical_axis_turns
description: "pure rotations about the optical axis (100, 150, 170 deg), half- and full-turn alpha, gantry and free camera"
base: scenarios/paper_sim_6dof.yaml
set:
  - texture=textures/natural.png
  - camera.width=320
  - camera.height=240
sampler:
  kind: list
  poses:
    - [0, 0, 0, 0, 0, 100]
    - [0, 0, 0, 0, 0, -100]
    - [0, 0, 0, 0, 0, 150]
    - [0, 0, 0, 0, 0, -150]
    - [0, 0, 0, 0, 0, 170]
    - [0, 0, 0, 0, 0, -170]
laws: [moments]
variants:
  - name: gantry_half_turn
    set: [servo.moments.alpha=half_turn]
  - name: gantry_full_turn
    set: [servo.moments.alpha=full_turn]
  - name: free_half_turn
    set: [robot.model=free_camera, servo.moments.alpha=half_turn]
  - name: free_full_turn
    set: [robot.model=free_camera, servo.moments.alpha=full_turn]
success:
  translation_mm: 1.0
  rotation_deg: 0.1
max_iterations: 1500
