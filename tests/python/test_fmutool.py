"""The FMU Manipulation Toolbox's checker (`fmutool -check`: the FMI 2.0 schema and its semantic
rules) accepts every FMU of the bundle, and refuses one whose modelDescription breaks them."""
import pathlib
import subprocess
import sys
import zipfile

import pytest

from conftest import ALL_FMUS

FMUTOOL = pathlib.Path(sys.executable).parent / "fmutool"


def check(path) -> str:
    p = subprocess.run([str(FMUTOOL), "-input", str(path), "-check"], capture_output=True, text=True, timeout=300)
    return p.stdout + p.stderr


@pytest.mark.parametrize("name", ALL_FMUS)
def test_the_toolbox_checker_finds_no_error(fmus, name):
    out = check(fmus / f"{name}.fmu")
    assert "This FMU seems to be compliant with FMI-2.0." in out, out
    assert "No semantic error against the FMI-2 standard." in out, out
    assert "ERROR" not in out, out


def test_the_toolbox_checker_refuses_an_fmu_whose_outputs_are_not_outputs(fmus, tmp_path):
    # the control: the same FMU with every output's causality misspelt
    bad = tmp_path / "sensors.fmu"
    with zipfile.ZipFile(fmus / "sensors.fmu") as src, zipfile.ZipFile(bad, "w") as dst:
        for item in src.infolist():
            data = src.read(item)
            if item.filename == "modelDescription.xml":
                data = data.replace(b'causality="output"', b'causality="outpt"')
            dst.writestr(item, data)
    out = check(bad)
    assert "error(s) found" in out and "No semantic error" not in out, out
