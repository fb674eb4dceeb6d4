# Pushing over barrels and shoves (README, "Studies"): the Fig. 11 push to (3, 0), with the
# barrel's mass (the paper's is 8 kg, empty), its floor and tool frictions and the lateral
# shove at t = 8 s drawn from ranges around the paper's. Whether the EE keeps contact after a
# shove is chaotic (README, "What is reproducible"): the study reports it as a rate.
study: pushing
scenario: ../paper/fig11_pushing.yaml
trials: 200
seed: 1
vary:
  environment.barrel.mass_kg: {uniform: [4, 16]}
  environment.barrel.friction: {uniform: [0.2, 0.6]}
  environment.barrel.contact_friction: {uniform: [0.2, 0.6]}
  environment.perturbation.force_N: [0, {choice: [{uniform: [-60, -10]}, {uniform: [10, 60]}]}, 0]
pass:
  arrived: barrel_goal_dist_at_arrival_m < 0.5
  kept_contact: contact_lost_after_s == 0
  finite: non_finite_ticks == 0
metrics: [barrel_goal_dist_at_arrival_m, barrel_min_goal_dist_m, contact_fraction,
          max_lateral_after_perturbation_m, arrival_s]
