# The Slurm test's study (tests/slurm/): 40 short random courses, 3 s each with lidar noise,
# so that a 4-task array and its merge finish in seconds and the merged table can be compared
# byte for byte with a single-process run.
study: slurm_40
scenario: ../../scenarios/paper/fig8_slalom.yaml
trials: 40
seed: 7
set: [duration_s=3, lidar.noise=true]
vary:
  environment.obstacles[*].position_m: [{uniform: [-1.25, 2.25]}, {uniform: [0.5, 1.0]}]
  environment.obstacles[*].radius_m: {uniform: [0.05, 0.15]}
pass:
  clear: min_clearance_m >= 0.1
metrics: [rms_pos_err_mm, min_clearance_m]
