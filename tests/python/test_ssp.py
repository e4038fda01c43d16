"""`quadsim export-ssp` archives in independent consumers:

- the SSD and every SSV validate against the SSP 1.0 XML schemas (the XSDs `pyssp-standard`
  ships), checked with lxml;
- pyssp-standard's reader reads the components, connections, parameter values and experiment;
- libcosim (libcosimpy's SSP loader, its step from our OSP annotation) runs the exported
  `default` loop and equals `quadsim run default.ssp --jacobi` to 1e-12 at every step over 30 s,
  and the exported `ch4-qnmpc` loop to 1e-9 m over 40 s;
- fmpy's SSP support (`fmpy.ssp.simulation.simulate_ssp`) runs it differently, in the three
  ways the README states, and each is asserted here: it ignores the parameter bindings (they apply when passed by hand as its `parameter_set`), it
  sets every declared input connector to 0 for the first step, and it labels a row with the
  time at the start of the step whose results it holds.
"""
import csv
import math
import os
import pathlib
import subprocess
import zipfile

import pytest
from lxml import etree

import pyssp_standard
from pyssp_standard.ssp import SSP

ROOT = pathlib.Path(__file__).parents[2]
QUADSIM = os.environ.get("QUADSIM", str(ROOT / "target" / "release" / "quadsim"))
XSD = pathlib.Path(pyssp_standard.__file__).parent / "resources"
TOL = 1e-12


def quadsim(*args):
    r = subprocess.run([QUADSIM, *args], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return r.stdout


def export(fmus, tmp, scenario, *extra):
    out = tmp / f"{scenario}.ssp"
    quadsim("export-ssp", scenario, "--fmu-dir", str(fmus), "--out", str(out), "--quiet", *extra)
    return out


def results(out):
    with open(out / "results.csv") as f:
        rows = list(csv.reader(f))
    return {h: [float(r[i]) for r in rows[1:]] for i, h in enumerate(rows[0])}


def schema(name):
    return etree.XMLSchema(etree.parse(str(XSD / name)))


@pytest.mark.parametrize("scenario", ["default", "ch4-wind", "ch4-qnmpc", "default-sensed"])
def test_the_archive_validates_against_the_ssp_1_0_schemas(fmus, tmp_path, scenario):
    ssd_schema, ssv_schema = schema("SystemStructureDescription.xsd"), schema("SystemStructureParameterValues.xsd")
    with zipfile.ZipFile(export(fmus, tmp_path, scenario)) as z:
        ssd = etree.fromstring(z.read("SystemStructure.ssd"))
        assert ssd_schema.validate(ssd), ssd_schema.error_log
        ssvs = [n for n in z.namelist() if n.endswith(".ssv")]
        assert ssvs
        for n in ssvs:
            doc = etree.fromstring(z.read(n))
            assert ssv_schema.validate(doc), f"{n}: {ssv_schema.error_log}"
        # the schema is not a rubber stamp: a Connector without its required kind fails
        broken = etree.fromstring(z.read("SystemStructure.ssd"))
        broken.find(".//{*}Connector").attrib.pop("kind")
        assert not ssd_schema.validate(broken)


def test_pyssp_standard_reads_what_we_wrote(fmus, tmp_path):
    path = export(fmus, tmp_path, "ch4-qnmpc")
    with SSP(str(path), mode="r") as ssp:
        ssd = ssp.system_structure
        with ssd:
            assert (ssd.name, ssd.version) == ("ch4-qnmpc", "1.0")
            assert (ssd.default_experiment.start_time, ssd.default_experiment.stop_time) == (0.0, 40.0)
            comps = {c.name: c for c in ssd.system.elements}
            # plant, motors, controller and one signal FMU per time-varying input
            assert sorted(comps) == ["ctrl", "motors", "plant", "sig_plant_inertia_scale", "sig_plant_mass_scale"]
            assert comps["ctrl"].source == "resources/qnmpc.fmu"
            assert comps["sig_plant_mass_scale"].source == "resources/signal.fmu"
            ends = {(c.start_element, c.start_connector, c.end_element, c.end_connector) for c in ssd.connections()}
            assert ("sig_plant_mass_scale", "y", "plant", "mass_scale") in ends
            assert ("ctrl", "T", "motors", "T") in ends
            assert len(ends) == 19 + 4 + 4 + 2
        values = {}
        for s in ssp.ssv:
            with s:
                values[s.file_path.stem] = {p["name"]: p["type_value"].parameter["value"] for p in s.ssv_elem.parameters}
    # the scenario-wide w_max = 600 reaches motors and controller; the start position the plant
    assert float(values["motors"]["w_max"]) == 600.0 and float(values["ctrl"]["w_max"]) == 600.0
    assert [float(values["plant"][k]) for k in ("x0", "y0", "z0")] == [0.0, 0.8, -0.5]
    # m(1 + 0.2 sin(0.5 t) + gamma): 1, the sine, and gamma drawn from the seed, in (-0.125, 0.125)
    m = values["sig_plant_mass_scale"]
    assert float(m["offset[1]"]) == 1.0 and float(m["amplitude[2]"]) == 0.2 and float(m["omega[2]"]) == 0.5
    assert -0.125 < float(m["offset[3]"]) < 0.125 and float(m["offset[3]"]) != 0.0


def libcosim_against_jacobi(fmus, tmp_path, scenario, stop, watch):
    """Run the exported `scenario` in libcosim (its step from our OSP annotation) and
    `quadsim run <archive> --jacobi`; the largest difference per watched column, row by row."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver

    path = export(fmus, tmp_path, scenario)
    quadsim("run", str(path), "--jacobi", "--allow-loss", "--quiet", "--no-plots", "--out", str(tmp_path / "j"))
    ours = results(tmp_path / "j")
    ex = CosimExecution.from_ssp_file(ssp_path=str(path))
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    idx = {n: ex.slave_index_from_instance_name(n) for n in watch}
    refs = {n: {v.name.decode(): v.reference for v in ex.slave_variables(idx[n])} for n in watch}
    rows = round(stop / 0.01)
    worst = {}
    for row in range(1, rows + 1):
        assert ex.step(step_count=1)
        for n, names in watch.items():
            for name, v in zip(names, obs.last_real_values(idx[n], [refs[n][k] for k in names])):
                key = f"{n}.{name}"
                worst[key] = max(worst.get(key, 0.0), abs(v - ours[key][row]))
    assert len(ours["time"]) == rows + 1
    return ours, worst


def test_libcosim_runs_the_exported_loop_like_our_jacobi_run(fmus, tmp_path):
    watch = {"plant": ["x", "y", "z", "phi", "theta", "psi"], "ctrl": ["T", "tau_x", "tau_y", "tau_z", "x_ref"], "wind": ["wind_vx"]}
    ours, worst = libcosim_against_jacobi(fmus, tmp_path, "default", 30.0, watch)
    for key, d in worst.items():
        assert d <= TOL * max(1.0, max(abs(x) for x in ours[key])), f"{key}: libcosim and quadsim --jacobi differ by {d:e}"
    # the wind's W20 = 5 m/s binding reached libcosim: the gust is the seeded one of our run
    assert max(abs(x) for x in ours["wind.wind_vx"]) > 0.1
    print(f"libcosim from the SSP: 30 s, largest difference {max(worst.values()):.1e}")


def test_libcosim_and_our_jacobi_run_agree_on_the_quaternion_nmpc_from_the_first_step(fmus, tmp_path):
    # both initialise to consistent values (libcosim iterates the exchange in initialisation
    # mode, we repeat it until nothing moves), so the two Jacobi runs start from the same
    # command and stay together through the obstacle course
    watch = {"plant": ["x", "y", "z"], "ctrl": ["T", "tau_x"]}
    ours, worst = libcosim_against_jacobi(fmus, tmp_path, "ch4-qnmpc", 40.0, watch)
    position = max(worst[f"plant.{c}"] for c in "xyz")
    assert position <= 1e-9, f"libcosim and quadsim --jacobi differ by {position:e} m in position"
    print(f"ch4-qnmpc in libcosim against quadsim --jacobi: 40 s, position within {position:.1e} m, thrust within {worst['ctrl.T']:.1e} N")


def test_fmpy_runs_the_exported_loop_with_its_documented_differences(fmus, tmp_path):
    from fmpy.ssp.simulation import simulate_ssp

    path = export(fmus, tmp_path, "default")
    quadsim("run", "default", "--jacobi", "--quiet", "--no-plots", "--fmu-dir", str(fmus), "--out", str(tmp_path / "j"))
    ours = results(tmp_path / "j")
    stop = 2.0
    theirs = simulate_ssp(str(path), stop_time=stop, step_size=0.01)
    n = len(theirs)
    assert n in (200, 201)  # `time += step_size` until stop: rounding decides the last row
    t = [float(x) for x in theirs["time"]]
    # 1. a row holds the values after the step that starts at its time: fmpy's row k is our row
    #    k + 1; the reference is a function of time only, and matches that way once the bindings
    #    are applied (2.)
    # 2. the parameter bindings are ignored: the wind blows at its default intensity (W20 =
    #    7.7 m/s, sigma_w = 0.77 m/s) instead of the W20 = 5 m/s of the binding (0.5 m/s) ...
    assert abs(theirs["wind.sigma_w"][-1] - 0.77) < 1e-12
    assert abs(ours["wind.sigma_w"][-1] - 0.5) < 1e-12
    # ... and gets them when they are passed by hand (fmpy's parameter_set), from our SSV files
    class P:
        def __init__(self, name, value):
            self.name, self.value = name, value

    class S:
        parameters = []

    with zipfile.ZipFile(path) as z:
        for f in [x for x in z.namelist() if x.endswith(".ssv")]:
            inst = pathlib.Path(f).stem
            for p in etree.fromstring(z.read(f)).iter("{*}Parameter"):
                kind, v = etree.QName(p[0]).localname, p[0].get("value")
                value = {"Real": float, "Integer": int, "Boolean": lambda b: b == "true"}[kind](v)
                S.parameters.append(P(f"{inst}.{p.get('name')}", value))
    bound = simulate_ssp(str(path), stop_time=stop, step_size=0.01, parameter_set=S)
    assert abs(bound["wind.sigma_w"][-1] - 0.5) < 1e-12
    for k in range(n - 1):
        assert abs(bound["ctrl.x_ref"][k] - ours["ctrl.x_ref"][k + 1]) <= 1e-12, f"row {k}"
        assert abs(t[k] - 0.01 * k) < 1e-9
    # 3. every input connector is 0 for the first step (fmpy starts connectors at 0.0, not at
    #    the connected outputs' initial values): the rotors stand still for 10 ms, the vehicle
    #    falls freely, vz = -g h = -0.098 m/s after the first step, where ours hovers
    assert abs(bound["plant.vz"][0] - (-9.806 * 0.01)) < 2e-3
    assert abs(ours["plant.vz"][1]) < 1e-2
    # so the trajectories differ (not within 1e-9), but both fly the helix
    diff = max(abs(bound["plant.z"][k] - ours["plant.z"][k + 1]) for k in range(n - 1))
    assert 1e-6 < diff < 0.05, diff
    print(f"fmpy SSP (bindings passed by hand) against quadsim --jacobi over {stop} s: largest |dz| {diff:.2e} m")


def test_an_exported_archive_runs_back_in_quadsim_with_the_same_numbers(fmus, tmp_path):
    # the Rust tests compare every column for three scenarios; here the CLI round trip once more,
    # through the metrics
    import json

    path = export(fmus, tmp_path, "ch4-wind", "--stop", "5")
    quadsim("run", str(path), "--quiet", "--no-plots", "--out", str(tmp_path / "a"))
    quadsim("run", "ch4-wind", "--stop", "5", "--quiet", "--no-plots", "--fmu-dir", str(fmus), "--out", str(tmp_path / "b"))
    a, b = (json.load(open(tmp_path / x / "metrics.json")) for x in "ab")
    assert a["status"] == b["status"] == "ok"
    assert math.isclose(a["prmse_cm"], b["prmse_cm"], rel_tol=0, abs_tol=1e-12)
