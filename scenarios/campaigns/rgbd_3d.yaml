# The RGB-D camera's faults (perturbations.depth_sensor, docs/3d_scenes.md "The RGB-D camera") on
# the law that reads each frame's depth at its reference tuning: dom, whose mean interaction
# matrix takes the current image's L with servo.depth: current (the other laws' L at the desired
# image reads the desired view's clean render only). Three scenes: the relief at 5 % of Z*, the
# blocks (step 0.03 m: walls, so depth edges) and the torus world; each clean and at two levels:
#   consumer: noise 0.0015 Z^2 (1.5 mm at 1 m), 1 mm steps, no return within 1 cm of a depth jump
#             or beyond 75 degrees of incidence;
#   poor:     noise 0.005 Z^2, 4 mm steps, edges and grazing as above, one frame late, and the
#             depth map 1.5 px and 0.5 degrees off the intensity image.
# The poses and set-up are scenes_3d.yaml's (15 poses, free camera): 15 x 9 = 135 runs.
# Results: docs/rgbd_3d/.
name: rgbd_3d
description: "dom with servo.depth current under the RGB-D camera's faults at two levels, relief, blocks and the torus world"
base: scenarios/paper_sim_6dof.yaml
set:
  - texture=textures/natural.png
  - camera.width=320
  - camera.height=240
  - robot.model=free_camera
  - servo.depth=current
sampler:
  kind: random
  shells: 5
  per_shell: 3
  seed: 2013
  translation_m: [0.0, 0.25]
  rotation_deg: [0.0, 40.0]
laws: [dom]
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
