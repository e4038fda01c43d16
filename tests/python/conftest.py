"""Shared fixtures: where the packed FMUs are (tests/run.sh packs them into FMU_DIR)."""
import os
import pathlib

import pytest

EXPECTED_FMUS = ["quadrotor", "motors", "dryden_wind"]
CONTROLLER_FMUS = ["ibc", "smc", "dsmc", "pid", "nmpc", "psmc", "qnmpc"]
# the SSP export's stand-in for master-driven inputs
SOURCE_FMUS = ["signal"]
# simulated sensing
SENSING_FMUS = ["sensors", "estimator"]
ALL_FMUS = EXPECTED_FMUS + CONTROLLER_FMUS + SOURCE_FMUS + SENSING_FMUS


def fmu_dir() -> pathlib.Path:
    d = pathlib.Path(os.environ.get("FMU_DIR", pathlib.Path(__file__).parents[2] / "target" / "fmus"))
    missing = [n for n in ALL_FMUS if not (d / f"{n}.fmu").exists()]
    if missing:
        raise RuntimeError(f"{d} lacks {missing}: run the README's build command (quadsim pack) first")
    return d


@pytest.fixture(scope="session")
def fmus() -> pathlib.Path:
    return fmu_dir()


# Hover: every rotor at sqrt(m g / (4 b)).
M, G, B = 0.486, 9.806, 2.9842e-5
HOVER = (M * G / (4 * B)) ** 0.5
