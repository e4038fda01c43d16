"""The Python package `quadsim` (python/, PyO3): the same runs and sweeps as the CLI, errors as
exceptions, threads that run in parallel, sweeps on a process pool and on a Dask LocalCluster,
the notebook headless."""
import csv
import json
import os
import pathlib
import subprocess
import sys
import threading

import pandas as pd
import pytest

import quadsim

ROOT = pathlib.Path(__file__).parents[2]
QUADSIM = os.environ.get("QUADSIM", str(ROOT / "target" / "release" / "quadsim"))
TOL = 1e-12
# wall-clock columns: different in any two runs
TIMING = {"loop_seconds", "real_time_factor"}


def cli(*args):
    r = subprocess.run([QUADSIM, *args], capture_output=True, text=True)
    return r


def test_run_default_equals_the_cli(fmus, tmp_path):
    r = quadsim.run("default", fmu_dir=fmus)
    assert r.ok and r.status == "ok"
    c = cli("run", "default", "--quiet", "--no-plots", "--fmu-dir", str(fmus), "--out", str(tmp_path / "cli"))
    assert c.returncode == 0, c.stderr
    with open(tmp_path / "cli" / "results.csv") as f:
        rows = list(csv.reader(f))
    ours = r.frame()
    assert list(ours.columns) == rows[0][1:]
    assert len(ours) == len(rows) - 1 == 3001
    assert [float(x[0]) for x in rows[1:]] == list(ours.index)
    for j, name in enumerate(rows[0][1:], start=1):
        col = ours[name].to_numpy()
        for i, row in enumerate(rows[1:]):
            ref = float(row[j])
            assert abs(col[i] - ref) <= TOL * max(1.0, abs(ref)), f"{name} row {i}"
    # metrics.json: every key the same; the numbers to 1e-12 (wall-clock figures, the call
    # timings and how the run was launched aside)
    theirs = json.load(open(tmp_path / "cli" / "metrics.json"))
    assert set(r.metrics) == set(theirs)

    def compare(a, b, path):
        if path.split(".")[-1] in {"wall_seconds", "loop_seconds", "real_time_factor", "step_time_us", "provenance"} or "step_time" in path or "call_time" in path:
            return
        if isinstance(a, dict):
            assert set(a) == set(b), path
            for k in a:
                compare(a[k], b[k], f"{path}.{k}")
        elif isinstance(a, list):
            assert len(a) == len(b), path
            for i, (x, y) in enumerate(zip(a, b)):
                compare(x, y, f"{path}[{i}]")
        elif isinstance(a, float) and isinstance(b, (int, float)):
            assert abs(a - b) <= TOL * max(1.0, abs(b)), path
        else:
            assert a == b, path

    compare(r.metrics, theirs, "metrics")
    assert r.metrics["provenance"]["scenario"] == "default"
    # to_csv copies the CSV byte for byte
    r.to_csv(tmp_path / "copy.csv")
    assert (tmp_path / "copy.csv").read_bytes() == (tmp_path / "cli" / "results.csv").read_bytes()


def test_errors_are_exceptions_with_the_masters_messages(fmus, tmp_path):
    with pytest.raises(quadsim.ScenarioError, match="did you mean 'default'"):
        quadsim.load("defualt")
    with pytest.raises(quadsim.QuadsimError, match="has no variable 'W21'; did you mean 'W20'"):
        quadsim.run("default", set={"wind.W21": 1.0}, fmu_dir=fmus, stop=0.1)
    with pytest.raises(quadsim.ScenarioError, match="is not a number or boolean"):
        quadsim.run("default", set={"wind.W20": "strong"}, fmu_dir=fmus)
    s = quadsim.load("default")
    with pytest.raises(quadsim.ScenarioError, match="no instance named 'plnt'"):
        s.set_parameter("plnt.z0", 1.0)
    assert len(s._edits) == 0  # a refused edit is not kept
    # an FMU that fails part-way: the plant refuses a negative mass scale at t = 0.5 s; the
    # error names file, instance and time, and the rows before it are in the result
    s.set_input("plant.mass_scale", [{"kind": "constant", "value": 1.0}, {"kind": "step", "value": -2.0, "start": 0.5}])
    with pytest.raises(quadsim.RunError, match=r"quadrotor.fmu: instance 'plant'.*t = 0.5") as e:
        quadsim.run(s, fmu_dir=fmus, stop=1.0)
    assert e.value.result.status == "failed"
    assert len(e.value.result.frame()) == 50 and "(50 rows kept in" in str(e.value)


def test_scenarios_are_inspected_and_edited(fmus):
    assert "default" in quadsim.scenarios() and "ch4-qnmpc" in quadsim.scenarios()
    s = quadsim.load("default")
    assert s.instances == ["plant", "motors", "ctrl", "wind"] and s.controller == "pid"
    assert s.parameters["wind.W20"] == 5.0 and s.parameters["K_x"] == 0.2
    s.stop = 2.0
    s.controller = "ibc"
    s.set_parameter("wind.W20", 0.0)
    s.set_input("plant.F_dist_x", {"kind": "step", "value": 0.5, "start": 1.0})
    assert (s.stop, s.controller, s.parameters["wind.W20"]) == (2.0, "ibc", 0.0)
    assert s.inputs["plant.F_dist_x"]["value"] == 0.5
    r = quadsim.run(s, fmu_dir=fmus)
    f = r.frame()
    assert f.index[-1] == 2.0 and "ibc" in r.metrics["provenance"]["title"]
    assert r.metrics["provenance"]["fmus"][2]["model_identifier"] == "ibc"
    # a pickled scenario is the same scenario
    import pickle

    t = pickle.loads(pickle.dumps(s))
    assert (t.stop, t.controller, t.inputs, t.parameters) == (s.stop, s.controller, s.inputs, s.parameters)


def test_the_gil_is_released_while_a_run_steps(fmus):
    # while a run steps in another thread, this thread keeps executing Python: with the GIL held
    # by the run it could not (the counter would stand still for the run's whole length)
    s = quadsim.load("default")
    s.controller = "nmpc"
    s.stop = 6.0
    results = []
    worker = threading.Thread(target=lambda: results.append(quadsim.run(s, fmu_dir=fmus)))
    count = 0
    worker.start()
    while worker.is_alive():
        count += 1
    worker.join()
    assert len(results) == 1 and results[0].ok
    print(f"Python loop iterations while the run stepped: {count}")
    assert count > 100_000, count
    # two runs in two threads give the same numbers as one
    pair = []
    threads = [threading.Thread(target=lambda: pair.append(quadsim.run(s, fmu_dir=fmus))) for _ in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert [r.metrics["prmse_cm"] for r in pair] == [results[0].metrics["prmse_cm"]] * 2


def sweep_args(fmus):
    s = quadsim.load("default")
    s.stop = 3.0
    return s, dict(seeds=range(2), controllers=["pid", "ibc"], grid={"wind.W20": [2.0, 8.0]}, fmu_dir=fmus, progress=False)


def assert_same_rows(a: pd.DataFrame, b: pd.DataFrame):
    assert list(a.columns) == list(b.columns)
    assert len(a) == len(b)
    for col in a.columns:
        if col in TIMING:
            continue
        for i, (x, y) in enumerate(zip(a[col], b[col])):
            if isinstance(x, str) or isinstance(y, str) or pd.isna(x) or pd.isna(y):
                assert (pd.isna(x) and pd.isna(y)) or str(x) == str(y), f"{col} row {i}: {x!r} vs {y!r}"
            else:
                assert abs(float(x) - float(y)) <= TOL * max(1.0, abs(float(y))), f"{col} row {i}"


def test_a_dask_sweep_equals_the_local_sweep_and_the_cli(fmus, tmp_path):
    from dask.distributed import Client, LocalCluster

    s, args = sweep_args(fmus)
    local = quadsim.sweep(s, jobs=2, **args)
    assert len(local) == 8 and (local.status == "ok").all(), local
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, Client(cluster) as client:
        on_dask = quadsim.sweep(s, client=client, **args)
        shipped = quadsim.sweep(s, client=client, ship_fmus=True, **args)
    assert_same_rows(on_dask, local)
    assert_same_rows(shipped, local)
    out = tmp_path / "sweep.csv"
    c = cli("sweep", "default", "--stop", "3", "--seeds", "0..2", "--controllers", "pid,ibc", "--grid", "wind.W20=2,8", "--fmu-dir", str(fmus),
            "--jobs", "2", "--out", str(out), "--quiet")
    assert c.returncode == 0, c.stderr
    theirs = pd.read_csv(out, keep_default_na=True)
    theirs["controller"] = theirs["controller"].fillna("")
    theirs["reason"] = theirs["reason"].where(theirs["reason"].notna(), None)
    assert_same_rows(local, theirs)
    # the grid reached the wind: another gust, another error, for every controller and seed
    for (c_, seed), g in local.groupby(["controller", "seed"]):
        assert g[g["wind.W20"] == 8.0].prmse_cm.iloc[0] != g[g["wind.W20"] == 2.0].prmse_cm.iloc[0]


def test_a_failing_case_is_a_failed_row_not_a_lost_sweep(fmus):
    from dask.distributed import Client, LocalCluster

    s = quadsim.load("default")
    s.stop = 1.0
    # W20 = -1 is outside the wind FMU's range: that case cannot start; the others run
    args = dict(seeds=[0], grid={"wind.W20": [5.0, -1.0]}, fmu_dir=fmus, progress=False)
    local = quadsim.sweep(s, jobs=2, **args)
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, Client(cluster) as client:
        on_dask = quadsim.sweep(s, client=client, **args)
    for t in (local, on_dask):
        assert list(t.status) == ["ok", "failed"], t
        assert "outside its declared range" in t.reason.iloc[1]
    assert_same_rows(on_dask, local)


def test_the_notebook_runs_headless(fmus, tmp_path):
    import nbformat
    from nbclient import NotebookClient

    nb = nbformat.read(str(ROOT / "examples" / "notebook.ipynb"), as_version=4)
    os.environ["QUADSIM_FMU_DIR"] = str(pathlib.Path(fmus).resolve())
    try:
        NotebookClient(nb, timeout=600, kernel_name="python3", resources={"metadata": {"path": str(tmp_path)}}).execute()
    finally:
        os.environ.pop("QUADSIM_FMU_DIR", None)
    errors = [o for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", []) if o.get("output_type") == "error"]
    assert not errors, errors
    # the figure cell shows its figure (an inline PNG), as in a notebook opened by a person
    images = [o for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", []) if "image/png" in o.get("data", {})]
    assert images, "the executed notebook holds no image"
    assert any("PRMSE" in "".join(o.get("text", "")) for c in nb.cells for o in c.get("outputs", []))


def python_block_of_readme():
    text = (ROOT / "README.md").read_text()
    start = text.index("```python\n") + len("```python\n")
    return text[start:text.index("```", start)]


def test_the_readme_python_block_runs_as_a_script(fmus, tmp_path):
    # as a user saves it: a file run by python, the FMUs in ./fmus as the build command packs them
    (tmp_path / "fmus").symlink_to(pathlib.Path(fmus).resolve())
    script = tmp_path / "first.py"
    script.write_text(python_block_of_readme() + "\nprint('status', r.status, round(r.metrics['prmse_cm'], 3))\n")
    p = subprocess.run([sys.executable, str(script)], cwd=tmp_path, capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stderr
    assert "status ok" in p.stdout, p.stdout


def test_a_sweep_runs_from_a_script_without_a_main_guard(fmus, tmp_path):
    # the process pool's "spawn" workers do not re-import the script: it prints once
    script = tmp_path / "sweep_script.py"
    script.write_text(
        "import quadsim\n"
        f"t = quadsim.sweep('default', seeds=range(2), controllers=['pid'], fmu_dir={str(pathlib.Path(fmus).resolve())!r}, stop=1.0, jobs=2)\n"
        "print('rows', len(t), list(t.status))\n"
    )
    p = subprocess.run([sys.executable, str(script)], cwd=tmp_path, capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stderr
    assert p.stdout.count("rows 2") == 1 and "'ok', 'ok'" in p.stdout, p.stdout


def test_a_misspelt_parameter_is_refused_at_the_edit_and_figures_print_with_sensible_digits(fmus, monkeypatch):
    monkeypatch.setenv("QUADSIM_FMU_DIR", str(pathlib.Path(fmus).resolve()))
    s = quadsim.load("default")
    with pytest.raises(quadsim.ScenarioError, match=r"no variable 'W2O'; did you mean 'W20'\?"):
        s.set_parameter("wind.W2O", 8)
    with pytest.raises(quadsim.ScenarioError, match=r"parameter 'wind.W20' = nan is not a finite number"):
        s.set_parameter("wind.W20", float("nan"))
    with pytest.raises(quadsim.ScenarioError, match=r"set 'wind.W20' = inf is not a finite number"):
        quadsim.run(s, set={"wind.W20": float("inf")}, stop=0.1)
    r = quadsim.run(s.set_parameter("wind.W20", 8), stop=1.0)
    shown = repr(r)
    # one second from the start is mostly the initial transient: the verdict says which it is
    assert r.verdict in ("tracks", "degraded") and shown.startswith(f"Result('default', status ok, {r.verdict}, PRMSE ") and shown.endswith(" cm)"), shown
    assert len(shown.split("PRMSE ")[1].split(" ")[0].split(".")[1]) == 3, shown


FIXTURES = pathlib.Path(__file__).parents[1] / "fixtures"


@pytest.fixture(scope="module")
def faulty_fmu(tmp_path_factory) -> pathlib.Path:
    """The hand-written faulty C FMU of the Rust tests (tests/fixtures/faulty.c), packed."""
    import zipfile

    d = tmp_path_factory.mktemp("faulty")
    so = d / "faulty.so"
    subprocess.run([os.environ.get("CC", "cc"), "-shared", "-fPIC", "-O1", "-o", str(so), str(FIXTURES / "faulty.c")], check=True)
    fmu = d / "faulty.fmu"
    with zipfile.ZipFile(fmu, "w") as z:
        z.write(FIXTURES / "faulty.xml", "modelDescription.xml")
        z.write(so, "binaries/linux64/faulty.so")
    return fmu


@pytest.mark.parametrize(
    "mode, cause",
    [(9, "killed by signal 11"), (10, "killed by signal 6"), (11, "exited with code 3"), (12, r"no answer within 2 s \(call_timeout\)")],
)
def test_an_fmu_that_crashes_or_hangs_raises_and_the_interpreter_goes_on(faulty_fmu, fmus, tmp_path, mode, cause):
    # a third-party FMU runs in a process of its own: its crash is an exception here
    scn = tmp_path / "t.toml"
    scn.write_text(
        f"name = 'faulty'\nstop = 1.0\ncall_timeout = 2.0\n[[fmu]]\nname = 'f'\npath = '{faulty_fmu}'\n"
        f"parameters = {{ mode = {mode}, t_fail = 0.3 }}\n"
    )
    with pytest.raises(quadsim.RunError, match=rf"instance 'f': fmi2DoStep at t = 0.29 s: .*{cause}") as info:
        quadsim.run(str(scn), out=tmp_path / "out")
    r = info.value.result
    assert r.status == "failed" and r.verdict == "failed"
    with open(tmp_path / "out" / "results.csv") as f:
        assert sum(1 for _ in f) == 1 + 30  # the header and the rows before the fault
    # the interpreter goes on
    assert quadsim.run("default", stop=0.2, fmu_dir=fmus).ok


def test_the_bundle_s_loop_isolated_from_python_equals_it_in_process(fmus, tmp_path):
    a = quadsim.run("default", stop=1.0, fmu_dir=fmus, out=tmp_path / "here")
    b = quadsim.run("default", stop=1.0, fmu_dir=fmus, out=tmp_path / "isolated", isolate=True)
    assert (tmp_path / "here" / "results.csv").read_bytes() == (tmp_path / "isolated" / "results.csv").read_bytes()
    assert a.metrics["prmse_cm"] == b.metrics["prmse_cm"]


def test_the_loop_on_measurements_runs_and_sweeps_from_python(fmus, tmp_path):
    # sensors and estimator FMUs through quadsim.run and the sweep machinery
    r = quadsim.run("default-sensed", controller="psmc", stop=10.0, fmu_dir=fmus)
    assert r.ok and r.verdict == "tracks", repr(r)
    t = quadsim.sweep("default-sensed", seeds=range(2), controllers=["pid"], grid={"pose_latency": [0, 2]}, fmu_dir=fmus, stop=5.0, jobs=2)
    assert len(t) == 4 and set(t.status) == {"ok"}, t


def test_the_loop_on_measurements_sweeps_on_dask_as_on_the_process_pool(fmus):
    from dask.distributed import Client, LocalCluster

    args = dict(seeds=range(2), controllers=["pid"], grid={"noise_scale": [0.0, 1.0]}, fmu_dir=fmus, stop=3.0, progress=False)
    local = quadsim.sweep("default-sensed", jobs=2, **args)
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, Client(cluster) as client:
        on_dask = quadsim.sweep("default-sensed", client=client, ship_fmus=True, **args)
    assert len(on_dask) == 4 and set(on_dask.status) == {"ok"}, on_dask
    assert_same_rows(on_dask, local)
    # the grid reached the sensors: perfect sensors give the truth (the estimate's RMSE of
    # quantisation only, below 1 mm), the datasheet noise an estimate off by more
    perfect, noisy = on_dask[on_dask.noise_scale == 0.0], on_dask[on_dask.noise_scale == 1.0]
    assert (perfect.estimate_rmse_m < 1e-3).all() and (noisy.estimate_rmse_m > perfect.estimate_rmse_m.max()).all(), on_dask
