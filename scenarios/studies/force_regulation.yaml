# Force regulation over foams and set points (README, "Studies"): the Fig. 6 controller and
# table, one force step per trial held for 12 s, with the foam tip's spring drawn from 1500 to
# 6000 N/m (the model's is 3000 N/m, a guess: the paper does not give it) and the desired
# pressing force from 5 to 40 N (Fig. 6's range). The admittance law (6) never sees the
# stiffness, so what changes is how the error settles: a stiffer foam is a stiffer loop.
#
# The foam's stiffness is set on the compiled model, so the trials share one MJCF compile.
study: force_regulation
scenario: ../paper/fig6_force_regulation.yaml
trials: 200
seed: 1
set: [duration_s=12]
vary:
  sim.foam_stiffness_N_per_m: {uniform: [1500, 6000]}
  task.wrench_schedule:
    - {t_s: 0, wrench: [0, 0, {uniform: [-40, -5]}, 0, 0, 0]}
pass:
  settled: step0_settle_s < 6
  steady: max_abs_ss_err_N < 1
  finite: non_finite_ticks == 0
metrics: [step0_ss_err_N, step0_ss_err_true_N, step0_settle_s, step0_overshoot_N, rms_force_err_N]
