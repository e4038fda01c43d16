"""Our master against two independent FMI masters on the same closed loop (plant + motors +
Dryden wind + a controller on the helix, the built-in `default` scenario):

- the fmpy example (`examples/fmpy_closed_loop.py`, Gauss-Seidel order) gives the same results
  as `quadsim run default --controller C` to 1e-12, for a cascade and a predictive controller;
- libcosimpy (libcosim, Jacobi: every slave steps on the previous outputs, one step of delay per
  connection) gives the same results as `quadsim run --jacobi` to 1e-12, and its tracking error
  is compared with our Gauss-Seidel run's.
"""
import csv
import json
import os
import pathlib
import subprocess
import sys

import fmpy
import pytest
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave

ROOT = pathlib.Path(__file__).parents[2]
sys.path.insert(0, str(ROOT / "examples"))
import fmpy_closed_loop as cl  # noqa: E402

QUADSIM = os.environ.get("QUADSIM", str(ROOT / "target" / "release" / "quadsim"))
TOL = 1e-12


def quadsim_run(fmus, out, *extra):
    r = subprocess.run([QUADSIM, "run", "default", "--quiet", "--no-plots", "--fmu-dir", str(fmus), "--out", str(out), *extra],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    with open(out / "results.csv") as f:
        rows = list(csv.reader(f))
    header = rows[0]
    data = [[float(x) for x in r] for r in rows[1:]]
    return {h: [r[i] for r in data] for i, h in enumerate(header)}


def worst_difference(a, b):
    return max(abs(x - y) / max(1.0, abs(x)) for x, y in zip(a, b))


def prmse_cm(series, rows):
    e2 = [sum((series[f"plant.{a}"][k] - series[f"ctrl.{a}_ref"][k]) ** 2 for a in "xyz") for k in rows]
    return 100 * (sum(e2) / len(e2)) ** 0.5


@pytest.mark.parametrize("controller", ["pid", "ibc", "smc", "dsmc", "nmpc", "psmc", "qnmpc"])
def test_the_fmpy_example_equals_quadsim_run(fmus, tmp_path, controller):
    # the README's loop with every controller: real motors, the same numbers as quadsim
    ours = quadsim_run(fmus, tmp_path, "--controller", controller)
    times, series, _ = cl.run(fmus, stop=30.0, controller=controller)
    assert len(times) == len(ours["time"]) == 3001
    assert worst_difference(times, ours["time"]) == 0.0
    for col, values in series.items():
        d = worst_difference(values, ours[col])
        assert d <= TOL, f"{controller}: {col} differs by {d}"
    # and the loop really flew the helix, as quadsim's metrics say
    with open(tmp_path / "metrics.json") as f:
        m = json.load(f)
    assert m["status"] == "ok" and cl.lost_at(times, series) is None, m["status_reason"]
    assert abs(cl.prmse_cm(series) - m["prmse_cm"]) <= 1e-9 * m["prmse_cm"]
    assert m["prmse_cm"] < 20.0, f"{controller}: PRMSE {m['prmse_cm']} cm"
    err = [((ours["plant.x"][k] - ours["ctrl.x_ref"][k]) ** 2 + (ours["plant.y"][k] - ours["ctrl.y_ref"][k]) ** 2) ** 0.5
           for k in range(2500, 3001)]
    assert max(err) < 0.1, f"{controller}: error {max(err)} m at the end"


def test_the_fmpy_example_runs_as_a_script(fmus, tmp_path):
    out = tmp_path / "loop.csv"
    r = subprocess.run([sys.executable, str(ROOT / "examples" / "fmpy_closed_loop.py"), str(fmus), "--stop", "2", "--csv", str(out)],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "PRMSE" in r.stdout
    with open(out) as f:
        rows = list(csv.reader(f))
    assert rows[0][0] == "time" and len(rows) == 202


def vrs(path):
    return {v.name: v for v in fmpy.read_model_description(str(path)).modelVariables}


def test_libcosim_jacobi_equals_quadsim_jacobi(fmus, tmp_path):
    stop = 10.0
    ours = quadsim_run(fmus, tmp_path, "--jacobi")
    ex = CosimExecution.from_step_size(step_size=10_000_000)  # 10 ms in ns
    idx, var = {}, {}
    for name, file in cl.FILES.items():
        idx[name] = ex.add_local_slave(CosimLocalSlave(fmu_path=str(fmus / file), instance_name=name))
        var[name] = vrs(fmus / file)
        for k, v in cl.PARAMETERS[name].items():
            sv = var[name][k]
            if sv.type == "Real":
                ex.real_initial_value(idx[name], sv.valueReference, float(v))
            elif sv.type == "Integer":
                ex.integer_initial_value(idx[name], sv.valueReference, int(v))
            else:
                ex.boolean_initial_value(idx[name], sv.valueReference, bool(v))

    def connect(a, b, names):
        for n in names:
            assert ex.connect_real_variables(idx[a], var[a][n].valueReference, idx[b], var[b][n].valueReference) == 0

    connect("plant", "ctrl", cl.STATE)
    connect("ctrl", "motors", cl.WRENCH)
    connect("motors", "plant", cl.ROTORS)
    connect("wind", "plant", cl.WIND)
    connect("plant", "wind", cl.WIND_IN)
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    watch = {"plant": ["x", "y", "z", "phi", "theta", "psi"], "ctrl": cl.WRENCH + ["x_ref", "y_ref", "z_ref"]}
    theirs = {f"{name}.{n}": [] for name, names in watch.items() for n in names}
    compared = 0
    for row in range(1, int(round(stop / 0.01)) + 1):
        assert ex.step(step_count=1)
        for name, names in watch.items():
            values = obs.last_real_values(idx[name], [var[name][n].valueReference for n in names])
            for n, v in zip(names, values):
                ref = ours[f"{name}.{n}"][row]
                assert abs(v - ref) <= TOL * max(1.0, abs(ref)), f"{name}.{n} at t = {row * 0.01}: libcosim {v}, quadsim {ref}"
                theirs[f"{name}.{n}"].append(v)
                compared += 1
    assert compared == 1000 * 13
    # the tracking error of the Jacobi loop (one step of delay per connection) against ours
    # (Gauss-Seidel, no delay) over the same 10 s: the delay costs a little, not the helix
    gs = quadsim_run(fmus, tmp_path / "gs")
    rows = range(1, 1001)
    jacobi = prmse_cm(theirs, range(0, 1000))
    ours_gs = prmse_cm(gs, rows)
    print(f"PRMSE over 10 s: libcosim (Jacobi) {jacobi:.3f} cm, quadsim (Gauss-Seidel) {ours_gs:.3f} cm")
    assert abs(jacobi - ours_gs) <= 0.25 * ours_gs, f"Jacobi {jacobi} cm against Gauss-Seidel {ours_gs} cm"


def test_hover_holds_its_setpoint_exactly_with_jacobi_stepping_too(fmus, tmp_path):
    # the initial values settle before the first step whatever the stepping order: the motors
    # start from the command the controller computed from the plant's initial state
    for order in ([], ["--jacobi"]):
        out = tmp_path / ("j" if order else "gs")
        r = subprocess.run([QUADSIM, "run", "hover", "--quiet", "--no-plots", "--fmu-dir", str(fmus), "--out", str(out), *order],
                           capture_output=True, text=True)
        assert r.returncode == 0, r.stderr
        m = json.load(open(out / "metrics.json"))
        assert m["status"] == "ok" and m["max_position_error_m"] <= 1e-9, (order, m["max_position_error_m"])
        with open(out / "results.csv") as f:
            rows = list(csv.DictReader(f))
        assert float(rows[0]["motors.tau_x_real"]) == 0.0 and float(rows[0]["ctrl.tau_x"]) == 0.0, rows[0]
