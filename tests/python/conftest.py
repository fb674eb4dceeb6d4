# Shared fixtures: the source tree (scenarios, models) and the built CLI, from the environment
# ctest sets (MMSIM_SOURCE_DIR, MMSIM_BINARY_DIR; PYTHONPATH holds the module).
import os
import pathlib

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("MMSIM_SOURCE_DIR",
                                         pathlib.Path(__file__).resolve().parents[2]))
BINARY_DIR = pathlib.Path(os.environ.get("MMSIM_BINARY_DIR", SOURCE_DIR / "build"))
FIGURE8 = SOURCE_DIR / "scenarios/paper/table1/figure8_pose.yaml"


@pytest.fixture(scope="session")
def figure8():
    return FIGURE8


@pytest.fixture(scope="session")
def mmsim_cli():
    cli = BINARY_DIR / "mmsim"
    if not cli.exists():
        pytest.fail(f"the mmsim CLI is not built: {cli} (build the project first)")
    return cli
