#!/usr/bin/env bash
# Installs the Debian 12 packages mmsim needs, if any are missing. Safe to run again.
# Sourced by tools/test.sh and tools/run.sh; runs apt-get only when something is missing.
set -euo pipefail

MMSIM_PACKAGES=(
  build-essential cmake
  libeigen3-dev liburdfdom-dev libyaml-cpp-dev libcli11-dev libmujoco-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  liborocos-kdl-dev  # tests/scenario/robot/robot_kdl_test: the robots' kinematics against KDL
  libosmesa6-dev ffmpeg python3-matplotlib python3-numpy python3-yaml
  # tests/scenario: every scenario file validated against `mmsim schema` by a real validator
  python3-jsonschema
  # tools/fuzz.sh: clang 14 with libFuzzer and the sanitizer runtimes
  clang libfuzzer-14-dev libclang-rt-14-dev
  # tests/slurm: a single-node Slurm cluster (munged, slurmctld, slurmd) for tools/slurm/study.sbatch
  slurm-wlm munge
  # src/python: the `mmsim` Python module (pybind11) and its tests (tests/python, pytest)
  pybind11-dev python3-pytest
  # tests/install: the DEBs are checked by lintian (Debian's package checker), and their man
  # pages are generated from `mmsim --help` by help2man at build time
  lintian help2man
  # src/view: `mmsim view`, a GLFW 3 window; tests/view run it under an Xvfb server of their own
  libglfw3-dev xvfb xauth
  # src/ros: `mmsim ros sim|controller`, ROS 1 nodes (roscpp, librosbag); tests/ros start rosmaster
  ros-core-dev librosbag-dev python3-rostest libtf2-msgs-dev
)

missing=()
for pkg in "${MMSIM_PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
done

if ((${#missing[@]})); then
  echo "setup: installing missing packages: ${missing[*]}"
  if [[ $(id -u) -ne 0 ]]; then
    SUDO=sudo
    command -v sudo >/dev/null || { echo "setup: not root and no sudo; install: ${missing[*]}" >&2; exit 1; }
  else
    SUDO=
  fi
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
