"""Our master against two independent FMI masters on the same closed loop (plant + motors +
Dryden wind + PID on the helix, the built-in `default` scenario):

- an fmpy FMU2Slave loop in Gauss-Seidel order gives the same results as `quadsim run` to 1e-12;
- libcosimpy (libcosim, Jacobi: every slave steps on the previous outputs) gives the same
  results as `quadsim run --jacobi` to 1e-12.
"""
import csv
import os
import pathlib
import subprocess

import fmpy
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave

import closed_loop as cl

ROOT = pathlib.Path(__file__).parents[2]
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


def test_fmpy_gauss_seidel_loop_equals_quadsim_run(fmus, tmp_path):
    ours = quadsim_run(fmus, tmp_path)
    times, series, _ = cl.run(fmus, stop=30.0)
    assert len(times) == len(ours["time"]) == 3001
    assert worst_difference(times, ours["time"]) == 0.0
    for col, values in series.items():
        d = worst_difference(values, ours[col])
        assert d <= TOL, f"{col}: differs by {d}"
    # and the loop really flew the helix
    err = [((ours["plant.x"][k] - ours["ctrl.x_ref"][k]) ** 2 + (ours["plant.y"][k] - ours["ctrl.y_ref"][k]) ** 2) ** 0.5
           for k in range(2500, 3001)]
    assert max(err) < 0.1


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
    watch = {"plant": ["x", "y", "z", "phi", "theta", "psi"], "ctrl": cl.WRENCH + ["x_ref", "z_ref"]}
    compared = 0
    for k in range(1, int(stop / 0.5) + 1):
        assert ex.step(step_count=50)
        row = k * 50
        for name, names in watch.items():
            values = obs.last_real_values(idx[name], [var[name][n].valueReference for n in names])
            for n, v in zip(names, values):
                ref = ours[f"{name}.{n}"][row]
                assert abs(v - ref) <= TOL * max(1.0, abs(ref)), f"{name}.{n} at t = {row * 0.01}: libcosim {v}, quadsim {ref}"
                compared += 1
    assert compared == 20 * 12
