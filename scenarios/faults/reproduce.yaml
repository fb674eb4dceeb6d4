# The plan of the fault runs of `mmsim reproduce` (the keys as in ../paper/reproduce.yaml, whose
# comments document them). Reproduce follows it after the paper's plan, as this folder sits
# beside the paper's (--faults DIR names another folder, --no-faults leaves these runs out).
# It is not a scenario: `mmsim suite` leaves it out.
#
# Every fault scenario runs once with its own seed, as it is and with faults=[] (its fault-free
# twin, <name>_fault_free), both into OUT/faults/: the report's Faults section sets each fault
# run's metrics beside its twin's. No videos: 22 runs, and the plots tell the story.
runs:
  - files: "*"
    group: faults
    seeds: scenario
    out: faults
    video: none
    fault_free_twin: true
