"""The dryden_wind FMU under fmpy reproduces the Rust library's series for the same seed."""
import subprocess

import fmpy
import numpy as np
import pytest

from conftest import fmu_dir

QUADSIM = str(fmu_dir().parents[0] / "release" / "quadsim")


@pytest.mark.parametrize("mode,mode_index", [("exact", 0), ("matlab", 1)])
def test_fmu_alone_for_600_s_equals_the_library(fmus, tmp_path, mode, mode_index):
    csv = tmp_path / "lib.csv"
    subprocess.run([QUADSIM, "wind-series", "--mode", mode, "--seed", "42", "--w20", "5", "--airspeed", "10",
                    "--altitude", "20", "--seconds", "600", "--out", str(csv)], check=True)
    lib = np.genfromtxt(csv, delimiter=",", names=True)
    r = fmpy.simulate_fmu(str(fmus / "dryden_wind.fmu"), stop_time=600.0, step_size=0.01, output_interval=0.01,
                          start_values={"mode": mode_index, "seed": 42, "W20": 5.0, "airspeed_mode": 1, "airspeed": 10.0,
                                        "altitude": 20.0},
                          output=["gust_u", "gust_v", "gust_w", "wind_p", "wind_q", "wind_r", "wind_vx", "V_c"])
    assert len(r) == len(lib) == 60001
    for fmu_name, lib_name in [("gust_u", "u"), ("gust_v", "v"), ("gust_w", "w"), ("wind_p", "p"), ("wind_q", "q"), ("wind_r", "r")]:
        err = np.max(np.abs(r[fmu_name] - lib[lib_name]))
        assert err <= 1e-12, (fmu_name, err)
    assert np.std(r["gust_u"]) > 0.3, "the series is not trivially zero"
    assert np.all(r["V_c"] == 10.0)
    assert np.array_equal(r["wind_vx"], r["gust_u"]), "mean 0, heading 0: inertial x is the u axis"


def test_window_gates_the_gust_and_seeds_differ(fmus):
    base = {"seed": 3, "airspeed_mode": 1, "airspeed": 10.0, "t_on": 2.0, "t_off": 4.0}
    r = fmpy.simulate_fmu(str(fmus / "dryden_wind.fmu"), stop_time=6.0, step_size=0.01, output_interval=0.01,
                          start_values=base, output=["gust_u"])
    t, u = r["time"], r["gust_u"]
    assert np.all(u[t < 2.0 - 1e-9] == 0.0) and np.all(u[t > 4.0 + 1e-9] == 0.0)
    assert np.all(u[(t > 2.0 + 1e-9) & (t < 4.0 - 1e-9)] != 0.0)
    r2 = fmpy.simulate_fmu(str(fmus / "dryden_wind.fmu"), stop_time=6.0, step_size=0.01, output_interval=0.01,
                           start_values={**base, "seed": 4}, output=["gust_u"])
    assert not np.array_equal(r2["gust_u"], u)


def test_hover_uses_v_min_and_zero_airspeed_freezes(fmus):
    r = fmpy.simulate_fmu(str(fmus / "dryden_wind.fmu"), stop_time=1.0, step_size=0.01, start_values={"V_min": 1.5},
                          output=["V_c"])
    assert np.all(r["V_c"] == 1.5)
    r = fmpy.simulate_fmu(str(fmus / "dryden_wind.fmu"), stop_time=5.0, step_size=0.01,
                          start_values={"airspeed_mode": 1, "airspeed": 0.0}, output=["wind_vx", "wind_vz", "wind_q"])
    assert np.all(r["wind_vx"] == 0.0) and np.all(r["wind_vz"] == 0.0) and np.all(r["wind_q"] == 0.0)


def test_bad_wind_parameters_are_errors(fmus):
    for bad in [{"W20": -1.0}, {"span": 0.0}, {"T": 0.0}, {"altitude": 400.0}, {"T": 0.1, "span": 0.1, "airspeed_mode": 1}]:
        with pytest.raises(Exception, match="status 3"):
            fmpy.simulate_fmu(str(fmus / "dryden_wind.fmu"), stop_time=0.1, step_size=0.1 if "T" in bad and bad["T"] == 0.1 else 0.01,
                              start_values=bad)
