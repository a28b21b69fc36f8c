# Example of variants: the same poses with and without sensor noise (the run's seed seeds the
# noise, so each pose sees its own, reproducible noise) and with a Z* calibration error.
name: perturbed_example
base: scenarios/paper_sim_6dof.yaml
set: [texture=textures/natural.png, camera.width=320, camera.height=240]
sampler: {kind: grid, shells: 3, per_shell: 6, seed: 1, translation_m: [0.0, 0.15], rotation_deg: [0, 24]}
laws: [moments]
variants:
  - name: nominal
  - name: noise2
    set: ["perturbations.sensor.noise_sigma=2", "perturbations.sensor.seed={seed}"]
  - name: zstar_1p2
    set: ["perturbations.calibration.zstar_scale=1.2"]
success: {translation_mm: 1.0, rotation_deg: 0.1}
max_iterations: 600
