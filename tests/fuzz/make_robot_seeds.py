#!/usr/bin/env python3
"""Writes the robot-file seeds of urdf_loader_fuzz into corpus/urdf_loader_fuzz/.

One seed per shipped robot (models/robots/<name>/): its robot.yaml with arm.urdf pointing at
fuzz.urdf, the separator line "%%urdf%%", then that URDF's text (the layout urdf_loader_fuzz.cc
splits). The curated MJCF line is left out: the fuzzer's folder has no such file.
  /usr/bin/python3 tests/fuzz/make_robot_seeds.py
"""
import os
import re

HERE = os.path.dirname(os.path.abspath(__file__))
ROBOTS = os.path.join(HERE, "..", "..", "models", "robots")
OUT = os.path.join(HERE, "corpus", "urdf_loader_fuzz")
SEPARATOR = "\n%%urdf%%\n"


def main():
    for name in sorted(os.listdir(ROBOTS)):
        folder = os.path.join(ROBOTS, name)
        yaml_path = os.path.join(folder, "robot.yaml")
        if not os.path.isfile(yaml_path):
            continue
        with open(yaml_path, encoding="utf-8") as f:
            yaml = f.read()
        urdf_name = re.search(r"^  urdf: *(\S+)", yaml, re.M).group(1)
        with open(os.path.join(folder, urdf_name), encoding="utf-8") as f:
            urdf = f.read()
        yaml = re.sub(r"^(  urdf: *)\S+", r"\1fuzz.urdf", yaml, flags=re.M)
        yaml = re.sub(r"^curated_mjcf:.*\n", "", yaml, flags=re.M)
        out = os.path.join(OUT, f"seed_robot_{name}.txt")
        with open(out, "w", encoding="utf-8") as f:
            f.write(yaml.rstrip("\n") + SEPARATOR + urdf)
        print(out)


if __name__ == "__main__":
    main()
