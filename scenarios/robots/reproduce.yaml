# The plan of `mmsim reproduce` for this folder (found beside scenarios/paper): the paper's
# experiments on every shipped robot, each file once with its own seed, into robots/<robot>/
# under --out. Their table is the report's "Every robot" section (tools/robot_report.py). The
# keys are those of ../paper/reproduce.yaml.
runs:
  - files: "ur10_ridgeback/*"
    group: robots
    seeds: scenario
    out: robots/ur10_ridgeback
    video: none
  - files: "ur5e_ridgeback/*"
    group: robots
    seeds: scenario
    out: robots/ur5e_ridgeback
    video: none
  - files: "panda_ridgeback/*"
    group: robots
    seeds: scenario
    out: robots/panda_ridgeback
    video: none
  - files: "ur5e_husky/*"
    group: robots
    seeds: scenario
    out: robots/ur5e_husky
    video: none
