# Keys whose default follows another key: null (follow), then set by an override.
noise: {enabled: false}
environment:
  obstacles:
    - {position_m: [1, 0.5], radius_m: 0.1}
lidar: {enabled: null, noise: null, method: buckets, max_distance_m: 1.5}
#--set lidar.noise=true
#--set lidar.enabled=
