# Sensor noise sigma = 5 gray levels over many initial poses, with and without the dark-background
# mask (servo.moments.black_level, docs/robustness.md). A noisy run never reaches the 1e-6 feature
# tolerance, so it ends at max_iterations wherever it settles: success is judged on the final pose
# alone (< 2 mm and < 0.2 deg), the acceptance of the noise case (docs/robustness.md). 90 runs at
# 320x240.
name: noise_black_level
description: "moments law with sensor noise sigma = 5: plain vs servo.moments.black_level = 8, 30 poses"
base: scenarios/paper_sim_6dof.yaml
set: [texture=textures/natural.png, camera.width=320, camera.height=240]
sampler: {kind: random, shells: 3, per_shell: 10, seed: 5, translation_m: [0.0, 0.15], rotation_deg: [0, 24]}
laws: [moments]
variants:
  - name: nominal
  - name: noise5
    set: ["perturbations.sensor.noise_sigma=5", "perturbations.sensor.seed={seed}"]
  - name: noise5_black_level
    set: ["perturbations.sensor.noise_sigma=5", "perturbations.sensor.seed={seed}", "servo.moments.black_level=8"]
success: {translation_mm: 2.0, rotation_deg: 0.2}
max_iterations: 1500
