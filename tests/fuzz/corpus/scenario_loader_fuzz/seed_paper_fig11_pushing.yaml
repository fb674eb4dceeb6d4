# Fig. 11 (Section IV-G): pushing a barrel toward (x, y) = (3, 0) with the pushing law
# (13)-(15): v_push = 0.2 m/s, alpha_push = -0.5 (the paper prints 0.5 but uses -1..0, and its
# code -0.5; docs/sources.md §0), alpha_f = 0.01, f_T = 5 N; the other gains are the defaults (the paper
# gives none for this experiment). At t = 8 s a person shoves the barrel in +y: here a 25 N
# force pulse on the barrel for 0.5 s (12.5 N s; its size is not in the paper; it is chosen so
# the EE slips off the barrel, as in the paper's run, and the barrel strays about 0.3 m). The
# controller knows nothing about the barrel, only the FT reading.
#
# Placement (not in the paper): the `push` home puts the tip at (1.449, -0.154, 0.405) m in the
# base frame, tool axis +x; the base at y = 0.154 puts the tip on the target line y = 0, 5 cm
# short of the barrel. The barrel starts 4.7 m from the goal: the paper's timeline (perturbed
# at 8 s, back toward y = 0 by 25 s, pushed forward throughout at 0.2 m/s) needs at least
# 0.2 m/s * 25 s = 5 m of track. The barrel (docs/sources.md §0: a plastic drum, r 0.28 m, h 0.85 m, 8 kg,
# mu 0.4 on the floor, also taken for the foam on the drum) is pushed at 0.405 m, just below its
# centre of mass (0.425 m): it slides, it does not tip.
description: "Fig. 11: pushing a barrel to (3, 0), perturbed at t = 8 s"
duration_s: 35
robot:
  base: [-3.5, 0.154, 0]
  arm: push
task:
  mode: push
  trajectory: {type: point}
controller:
  push: {speed_mps: 0.2, alpha_push: -0.5, alpha_f_per_tick: 0.01, f_threshold_N: 5, goal_m: [3, 0]}
environment:
  barrel: {enabled: true, position_m: [-1.721, 0], radius_m: 0.28, height_m: 0.85, mass_kg: 8,
           friction: 0.4, contact_friction: 0.4}
  perturbation: {enabled: true, time_s: 8, duration_s: 0.5, force_N: [0, 25, 0]}
