# Random slalom courses (README, "Studies"): the Fig. 8 line and controller, lidar noise on,
# four posts one metre apart from x = -1 m, each jittered +-0.25 m along the line, on alternating
# sides of it at |y| in [0.5, 1.0] m (which side comes first is drawn too), radius in
# [0.05, 0.15] m, 1 m tall. Every trial also draws its own noise seed.
#
#   mmsim study run scenarios/studies/random_courses.yaml --jobs 2
#   mmsim study run ... --set controller.obstacles.footprint=box   # another footprint
#
# A trial is "completed" when the EE ends within 0.1 m of the line's end; "clear" when the true
# chassis box (not the controller's circle) keeps d_s = 0.1 m from every post.
study: random_courses
scenario: ../paper/fig8_slalom.yaml
trials: 1000
seed: 1
set: [lidar.noise=true]
vary:
  environment.obstacles:
    choice:
      - - {position_m: [{uniform: [-1.25, -0.75]}, {uniform: [0.5, 1.0]}], height_m: 1}
        - {position_m: [{uniform: [-0.25, 0.25]}, {uniform: [-1.0, -0.5]}], height_m: 1}
        - {position_m: [{uniform: [0.75, 1.25]}, {uniform: [0.5, 1.0]}], height_m: 1}
        - {position_m: [{uniform: [1.75, 2.25]}, {uniform: [-1.0, -0.5]}], height_m: 1}
      - - {position_m: [{uniform: [-1.25, -0.75]}, {uniform: [-1.0, -0.5]}], height_m: 1}
        - {position_m: [{uniform: [-0.25, 0.25]}, {uniform: [0.5, 1.0]}], height_m: 1}
        - {position_m: [{uniform: [0.75, 1.25]}, {uniform: [-1.0, -0.5]}], height_m: 1}
        - {position_m: [{uniform: [1.75, 2.25]}, {uniform: [0.5, 1.0]}], height_m: 1}
  environment.obstacles[*].radius_m: {uniform: [0.05, 0.15]}
pass:
  completed: final_pos_err_mm < 100
  chassis_clear: min_chassis_clearance_m >= 0.1
  no_contact: contacts_with_obstacles == 0
  finite: non_finite_ticks == 0
metrics: [rms_pos_err_mm, final_pos_err_mm, min_clearance_m, min_chassis_clearance_m,
          min_arm_clearance_m]
