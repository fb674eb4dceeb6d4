# Overrides as `mmsim run ... --set` passes them (scenario_loader_fuzz reads "#--set " lines).
#--set environment.obstacles[1].radius_m=0.15
#--set controller.Q[2]=5
#--set lidar={method: buckets}
#--set seed=2
duration_s: 5
controller:
  obstacles: {enabled: true}
environment:
  obstacles:
    - {position_m: [-1, -0.5], radius_m: 0.1, height_m: 1}
    - {position_m: [0, 0.5], radius_m: 0.1, height_m: 1}
