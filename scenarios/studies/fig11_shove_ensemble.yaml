# The Fig. 11 push under shoves as an ensemble (docs/studies.md, "Ensembles"): whether the EE
# keeps the barrel after a shove is chaotic (docs/reproducibility.md), so the finding is a rate
# over shoves of 15-35 N at 8 s, three noise seeds and two starts each (the file's, and one
# moved by 1e-9 m / 1e-9 rad): 30 trials. tests/scenario/figures/contact_experiments_test.cc
# runs the same ensemble over three shove times as well.
study: fig11_shove_ensemble
scenario: ../paper/fig11_pushing.yaml
ensemble:
  seeds: [1, 2, 3]
  starts: 2
  variants:
    - ["environment.perturbation.force_N=[0, 15, 0]"]
    - ["environment.perturbation.force_N=[0, 20, 0]"]
    - ["environment.perturbation.force_N=[0, 25, 0]"]
    - ["environment.perturbation.force_N=[0, 30, 0]"]
    - ["environment.perturbation.force_N=[0, 35, 0]"]
pass:
  arrived: barrel_goal_dist_at_arrival_m < 0.5
  kept_contact: contact_lost_after_s == 0
  finite: non_finite_ticks == 0
metrics: [barrel_goal_dist_at_arrival_m, contact_lost_after_s, max_lateral_after_perturbation_m]
