# The RGB-D camera's faults (perturbations.depth_sensor, docs/3d_scenes.md "The RGB-D camera") on
# every law through the desired view's depth: with servo.depth: desired each law's L at the
# desired image takes the depth map the RGB-D camera gives at teach, with its noise, quantisation,
# lost edges and grazing returns and misregistration (no latency: the view is taken once).
# rgbd_3d.yaml's scenes, levels and seeds, scenes_3d.yaml's tunings and 15 poses (free camera):
# 15 x 6 x 9 = 810 runs. Results: docs/rgbd_desired_3d/.
name: rgbd_desired_3d
description: "every law with servo.depth desired, the desired view's depth from the RGB-D camera with its faults at two levels, relief, blocks and the torus world"
base: scenarios/paper_sim_6dof.yaml
set:
  - texture=textures/natural.png
  - camera.width=320
  - camera.height=240
  - servo.moments.alpha=full_turn
  - servo.luminance.gain=30
  - robot.model=free_camera
  - servo.depth=desired
sampler:
  kind: random
  shells: 5
  per_shell: 3
  seed: 2013
  translation_m: [0.0, 0.25]
  rotation_deg: [0.0, 40.0]
laws: [moments, weighted_moments, luminance, hybrid, pgm, dom]
variants:
  - name: relief_clean
    set: [target.shape.kind=relief, target.shape.amplitude_m=0.04]
  - name: relief_consumer
    set: [target.shape.kind=relief, target.shape.amplitude_m=0.04, "perturbations.depth_sensor={noise_z2: 0.0015, quantize_mm: 1, edge_jump_m: 0.01, grazing_deg: 75, seed: 3}"]
  - name: relief_poor
    set: [target.shape.kind=relief, target.shape.amplitude_m=0.04, "perturbations.depth_sensor={noise_z2: 0.005, quantize_mm: 4, edge_jump_m: 0.01, grazing_deg: 75, latency_frames: 1, shift_px: [1.5, 0], rotation_deg: 0.5, seed: 3}"]
  - name: blocks_clean
    set: [target.shape.kind=blocks, target.shape.step_m=0.03]
  - name: blocks_consumer
    set: [target.shape.kind=blocks, target.shape.step_m=0.03, "perturbations.depth_sensor={noise_z2: 0.0015, quantize_mm: 1, edge_jump_m: 0.01, grazing_deg: 75, seed: 3}"]
  - name: blocks_poor
    set: [target.shape.kind=blocks, target.shape.step_m=0.03, "perturbations.depth_sensor={noise_z2: 0.005, quantize_mm: 4, edge_jump_m: 0.01, grazing_deg: 75, latency_frames: 1, shift_px: [1.5, 0], rotation_deg: 0.5, seed: 3}"]
  - name: torus_clean
    set: [scene=models/worlds/torus.xml]
  - name: torus_consumer
    set: [scene=models/worlds/torus.xml, "perturbations.depth_sensor={noise_z2: 0.0015, quantize_mm: 1, edge_jump_m: 0.01, grazing_deg: 75, seed: 3}"]
  - name: torus_poor
    set: [scene=models/worlds/torus.xml, "perturbations.depth_sensor={noise_z2: 0.005, quantize_mm: 4, edge_jump_m: 0.01, grazing_deg: 75, latency_frames: 1, shift_px: [1.5, 0], rotation_deg: 0.5, seed: 3}"]
success:
  translation_mm: 1.0
  rotation_deg: 0.1
max_iterations: 1500
