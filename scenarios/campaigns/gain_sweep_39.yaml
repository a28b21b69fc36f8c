# The 39 poses of moments_failures_39.yaml on the free camera with full-turn alpha, at the gains
# lambda = 0.1, 0.2, 0.5 and 1.0, each with max_iterations scaled by 0.5 / lambda: the evidence
# for the stop windows in time constants (docs/stop_rules.md, "Windows in time constants").
# Variants *_open have the no-progress and chatter rules off, so that scripts/stop-windows can
# measure the longest stretch without progress of the runs that succeed (keep_logs: true); the
# others run the default rules. 39 x 8 = 312 runs, about 15 min with --jobs 2.
name: gain_sweep_39
description: "the 39 hard poses, free camera, full-turn alpha, lambda 0.1-1.0, stop windows open and at their defaults"
base: scenarios/paper_sim_6dof.yaml
set:
  - texture=textures/natural.png
  - camera.width=320
  - camera.height=240
  - servo.moments.alpha=full_turn
  - robot.model=free_camera
sampler:
  kind: list
  poses:
    - [0.034447, 0.051377, 0.075909, 2.5536, -14.0278, -0.8724]  # run 428, diverged
    - [0.039438, 0.052821, -0.095878, 7.8129, -16.9542, 3.3801]  # run 880, diverged
    - [0.063323, -0.080967, 0.080257, -3.7372, -20.6046, -8.5393]  # run 900, max_iterations
    - [0.075762, 0.010954, -0.120595, 2.0366, -20.8601, -6.6356]  # run 908, joint_limit
    - [-0.014961, -0.055152, 0.121419, 1.5223, -19.6643, 0.8670]  # run 972, diverged
    - [-0.079329, 0.058690, 0.082637, 14.0131, -10.1633, -12.4753]  # run 1164, max_iterations
    - [-0.055986, 0.030722, -0.149319, 0.2545, -23.9353, -14.1139]  # run 1200, diverged
    - [-0.027565, 0.170959, 0.027880, 1.2643, -14.3810, 27.5409]  # run 1228, diverged
    - [-0.090727, 0.125083, 0.039884, 0.2251, -26.8134, 6.9970]  # run 1260, joint_limit
    - [0.065043, -0.103949, 0.155574, -0.6181, -24.6125, -2.2629]  # run 1276, max_iterations
    - [0.060359, 0.140521, -0.074946, -0.9438, -22.7924, 21.6132]  # run 1292, joint_limit
    - [0.158520, -0.038992, -0.043761, -19.8539, -14.6586, -9.7847]  # run 1328, joint_limit
    - [0.105485, -0.095351, -0.055804, -12.1799, -28.5734, 4.4112]  # run 1360, max_iterations
    - [-0.007829, -0.132821, -0.116097, 6.5412, -23.4142, -2.3572]  # run 1380, diverged
    - [0.147625, 0.016061, -0.069749, 6.8540, -24.0088, 16.0133]  # run 1384, max_iterations
    - [0.108580, 0.102722, 0.089998, -0.3698, -13.2632, -24.3570]  # run 1428, diverged
    - [-0.024502, 0.151715, 0.105598, -5.7310, -14.9130, -22.5303]  # run 1440, diverged
    - [0.079745, 0.028703, 0.174978, -9.9854, -20.9100, -18.0099]  # run 1452, max_iterations
    - [0.159971, 0.084770, 0.034732, 14.9566, -19.0090, 5.9088]  # run 1472, joint_limit
    - [0.025871, -0.099584, 0.121283, -1.7786, -27.0487, -14.4533]  # run 1508, max_iterations
    - [0.050470, -0.149958, -0.050106, 21.9719, -22.6635, -2.8088]  # run 1540, diverged
    - [0.050896, 0.122193, 0.111819, -13.9805, -13.8395, -23.6660]  # run 1564, joint_limit
    - [0.074776, 0.172344, 0.053993, -9.6604, -24.2532, -4.9782]  # run 1568, max_iterations
    - [0.073909, 0.012320, 0.228238, 25.1948, -19.0461, 16.3843]  # run 1636, diverged
    - [-0.184589, -0.038302, -0.109516, 13.4108, -32.1390, 18.1538]  # run 1680, diverged
    - [0.193251, -0.068634, 0.133819, -8.9248, -23.1060, -23.1934]  # run 1692, max_iterations
    - [-0.130841, -0.051237, 0.148738, -0.6760, -26.7053, -29.2775]  # run 1708, joint_limit
    - [0.215164, 0.029088, 0.028902, -6.2909, -20.8964, -23.9045]  # run 1720, joint_limit
    - [0.162166, 0.136798, -0.065527, -15.4906, -19.9147, -20.6752]  # run 1724, max_iterations
    - [0.217184, 0.077309, -0.071941, 0.1677, -25.7823, -24.0025]  # run 1752, joint_limit
    - [0.005310, -0.118250, 0.200365, -15.0785, -23.2945, -27.1860]  # run 1776, max_iterations
    - [-0.080078, -0.207184, 0.108867, -6.3592, -37.1555, 3.9391]  # run 1812, max_iterations
    - [-0.138590, -0.142318, 0.042683, -8.4989, 37.8655, -6.1528]  # run 1824, joint_limit
    - [0.218349, -0.050855, 0.034768, -7.6766, -22.6551, -27.9145]  # run 1844, max_iterations
    - [0.033950, -0.109094, -0.206363, -9.5628, 36.2386, 11.0409]  # run 1880, joint_limit
    - [0.088030, 0.097966, 0.171082, -29.7480, -26.5764, -0.5977]  # run 1892, joint_limit
    - [-0.055070, -0.178626, -0.163553, 2.6587, -33.8073, -15.8059]  # run 1896, max_iterations
    - [-0.131940, 0.082326, -0.154932, -19.4876, -27.2644, -3.5353]  # run 1916, diverged
    - [-0.122761, -0.065907, 0.187405, 9.6778, -31.3457, -16.7635]  # run 1992, diverged
laws: [moments]
variants:
  - name: gain_0_1_open
    set: [servo.moments.gain=0.1, servo.max_iterations=7500, servo.stop.no_progress_tau=0, servo.stop.chatter_jumps=0]
  - name: gain_0_2_open
    set: [servo.moments.gain=0.2, servo.max_iterations=3750, servo.stop.no_progress_tau=0, servo.stop.chatter_jumps=0]
  - name: gain_0_5_open
    set: [servo.moments.gain=0.5, servo.max_iterations=1500, servo.stop.no_progress_tau=0, servo.stop.chatter_jumps=0]
  - name: gain_1_0_open
    set: [servo.moments.gain=1.0, servo.max_iterations=750, servo.stop.no_progress_tau=0, servo.stop.chatter_jumps=0]
  - name: gain_0_1
    set: [servo.moments.gain=0.1, servo.max_iterations=7500]
  - name: gain_0_2
    set: [servo.moments.gain=0.2, servo.max_iterations=3750]
  - name: gain_0_5
    set: [servo.moments.gain=0.5, servo.max_iterations=1500]
  - name: gain_1_0
    set: [servo.moments.gain=1.0, servo.max_iterations=750]
success:
  translation_mm: 1.0
  rotation_deg: 0.1
keep_logs: true
