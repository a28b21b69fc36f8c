# The convergence domain of discrete orthogonal moments (law dom, docs/direct_laws.md) from the
# same 500 poses as convergence_domain.yaml (the same sampler, seed and scene: its shells of |dT|
# and |dR|, natural texture, 320x240), each run as the public implementation runs it: the image
# inverted (servo.dom.polarity: inverted, the default) and its parameters of 2022-11 (preset
# 2022_11, the default), with servo.interaction: mean (docs/direct_laws.md, "Reference tunings").
#   - every family on the gantry and on the free camera;
#   - Hahn with the direct polarity (I / 255), the control, on both robots;
#   - Hahn with the other presets on the free camera: pmvs's own combination at 30 Hz, and the
#     implementation's later sets (2023_05, head) at their own rate, 2 Hz (gain 0.03).
# 500 x 11 = 5500 runs, every gantry failure again on the free camera (attribution:
# counterfactual). docs/results.md has its table.
name: domain_dom
description: "success rate of dom (Tchebichef, Krawtchouk, Hahn; polarity; presets) vs initial displacement, gantry and free camera"
base: scenarios/paper_sim_6dof.yaml
set:
  - texture=textures/natural.png
  - camera.width=320
  - camera.height=240
  - servo.interaction=mean
sampler:
  kind: random
  shells: 5
  per_shell: 100
  seed: 2013
  translation_m: [0.0, 0.25]
  rotation_deg: [0.0, 40.0]
laws: [dom]
variants:
  - name: gantry_tchebichef
    set: [servo.dom.family=tchebichef]
  - name: gantry_krawtchouk
    set: [servo.dom.family=krawtchouk]
  - name: gantry_hahn
    set: [servo.dom.family=hahn]
  - name: gantry_hahn_direct
    set: [servo.dom.family=hahn, servo.dom.polarity=direct]
  - name: free_camera_tchebichef
    set: [robot.model=free_camera, servo.dom.family=tchebichef]
  - name: free_camera_krawtchouk
    set: [robot.model=free_camera, servo.dom.family=krawtchouk]
  - name: free_camera_hahn
    set: [robot.model=free_camera, servo.dom.family=hahn]
  - name: free_camera_hahn_direct
    set: [robot.model=free_camera, servo.dom.family=hahn, servo.dom.polarity=direct]
  - name: free_camera_hahn_pmvs
    set: [robot.model=free_camera, servo.dom.family=hahn, servo.dom.preset=pmvs]
  - name: free_camera_hahn_2023_05
    set: [robot.model=free_camera, servo.dom.family=hahn, servo.dom.preset=2023_05, camera.rate_hz=2]
  - name: free_camera_hahn_head
    set: [robot.model=free_camera, servo.dom.family=hahn, servo.dom.preset=head, camera.rate_hz=2]
success:
  translation_mm: 1.0
  rotation_deg: 0.1
attribution: counterfactual
max_iterations: 1500
