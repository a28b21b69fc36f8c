# Bad input: a campaign of 1000 shells of 1000000 poses (10^9 runs), more than a plan may hold.
base: scenarios/paper_sim_6dof.yaml
sampler: {kind: random, shells: 1000, per_shell: 1000000, seed: 1,
          translation_m: [0.005, 0.03], rotation_deg: [1, 5]}
laws: [moments]
