# The plan of `mmsim reproduce`: which scenario files of this folder run, how often, and where
# their runs go (under --out). It is not a scenario: `mmsim suite` leaves it out.
#
# Each *.yaml file below this folder runs as the first entry whose `files` pattern matches its
# path relative to this folder (fnmatch(3): `*` also matches `/`); a file no entry matches is
# not run (reproduce says so). Keys of an entry:
#   files  a pattern or a list of patterns
#   group  table | figure | faults: the report's part (runs.csv's group column)
#   seeds  command_line: once per --seeds value N (default 1,2,3), with the override seed=N,
#          as the paper averages three runs; scenario: once, with the file's own seed
#   out    the folder under --out; {seed} stands for N (required with seeds: command_line)
#   video  with --video, which runs record one: all (default), first_seed, none
#   grid   overrides as for `mmsim sweep --param`: a run per point of their Cartesian
#          product, named <file stem>_<key>-<value>...
#   fault_free_twin  true: each run also runs with the override faults=[], named <name>_fault_free,
#          beside it (default false; ../faults/reproduce.yaml, the plan of the fault runs)
runs:
  # Tables I and II.
  - files: "table*"
    group: table
    seeds: command_line
    out: "seed{seed}"
    video: first_seed
  # Fig. 10 is a sweep: both formulations over the weight w, from 0 (the normalisation) to
  # 1e4. The paper gives no values of w; in our units (the linear term w dt grad m' B u with
  # m ~ 0.3) the Objective form starts to trade tracking for manipulability above w ~ 100, so
  # the grid spans 0 .. 1e4. Fourteen runs of the same motion: no videos.
  - files: "fig10*"
    group: figure
    seeds: scenario
    out: figures
    video: none
    grid:
      - controller.manipulability.mode=objective,constraint
      - controller.manipulability.weight=0,10,100,300,1000,3000,10000
  # Every other experiment (the figures) once.
  - files: "*"
    group: figure
    seeds: scenario
    out: figures
