# The convergence domain of discrete orthogonal moments (law dom, docs/direct_laws.md), from the
# same 500 poses as convergence_domain.yaml (the same sampler, seed and scene: its shells of |dT|
# and |dR|, natural texture, 320x240), at the law's reference tuning (servo.dom defaults, with
# servo.interaction: mean): the reference family (Hahn) on the gantry and the free camera, and
# the three families (Tchebichef, Krawtchouk, Hahn) on the free camera (the law alone; add
# gantry variants with servo.dom.family for the others). servo.dom.polarity and servo.dom.preset
# are at their defaults (direct, pmvs): docs/direct_laws.md, "Polarity" and "Presets".
# 500 x 4 = 2000 runs, every gantry failure again on the free camera (attribution:
# counterfactual). docs/results.md has its table.
name: domain_dom
description: "success rate of dom (Tchebichef, Krawtchouk, Hahn) vs initial displacement, gantry and free camera"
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
  - name: gantry_hahn
    set: [servo.dom.family=hahn]
  - name: free_camera_tchebichef
    set: [robot.model=free_camera, servo.dom.family=tchebichef]
  - name: free_camera_krawtchouk
    set: [robot.model=free_camera, servo.dom.family=krawtchouk]
  - name: free_camera_hahn
    set: [robot.model=free_camera, servo.dom.family=hahn]
success:
  translation_mm: 1.0
  rotation_deg: 0.1
attribution: counterfactual
max_iterations: 1500
