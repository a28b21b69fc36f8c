# Fixed small campaign for the --jobs scaling figure in docs/campaigns.md (12 runs, 640x480).
name: scaling
base: scenarios/paper_sim_6dof.yaml
set: [texture=textures/natural.png]
sampler: {kind: random, shells: 2, per_shell: 6, seed: 11, translation_m: [0.02, 0.1], rotation_deg: [2, 15]}
laws: [moments]
max_iterations: 400
