"""fmpy 0.3.32 as the master: schema/structure validation and plain simulations."""
import fmpy
import numpy as np
import pytest
from fmpy.validation import validate_fmu

from conftest import ALL_FMUS, HOVER, M, G


@pytest.mark.parametrize("name", ALL_FMUS)
def test_validate_fmu_reports_no_problems(fmus, name):
    problems = validate_fmu(str(fmus / f"{name}.fmu"))
    assert problems == [], problems


@pytest.mark.parametrize("name", ALL_FMUS)
def test_every_variable_has_unit_and_description(fmus, name):
    md = fmpy.read_model_description(str(fmus / f"{name}.fmu"))
    assert md.fmiVersion == "2.0"
    assert md.coSimulation.modelIdentifier == name
    units = {u.name for u in md.unitDefinitions}
    for v in md.modelVariables:
        assert v.description, v.name
        if v.type == "Real" and name == "signal" and v.name.split("[")[0] in ("y", "offset", "amplitude", "outside"):
            assert v.unit is None, v.name  # the unit of the input the signal drives
        elif v.type == "Real":
            assert v.unit in units, (v.name, v.unit)
    outputs = {v.name for v in md.modelVariables if v.causality == "output"}
    assert {u.variable.name for u in md.outputs} == outputs


def test_plant_at_hover_input_stays_at_hover_for_10_s(fmus):
    start = {"z0": 1.0, **{f"omega[{i}]": HOVER for i in range(1, 5)}}
    r = fmpy.simulate_fmu(str(fmus / "quadrotor.fmu"), stop_time=10.0, step_size=0.01, output_interval=0.01,
                          start_values=start, output=["x", "y", "z", "qw", "T_applied"])
    assert len(r) == 1001 and abs(r["time"][-1] - 10.0) < 1e-9
    assert np.max(np.abs(r["z"] - 1.0)) < 1e-9
    assert np.max(np.abs(r["x"])) < 1e-12 and np.max(np.abs(r["y"])) < 1e-12
    assert np.max(np.abs(r["qw"] - 1.0)) < 1e-12
    assert abs(r["T_applied"][-1] - M * G) < 1e-9


def test_thesis_model_option_also_hovers(fmus):
    start = {"z0": 1.0, "model": 1, **{f"omega[{i}]": HOVER for i in range(1, 5)}}
    r = fmpy.simulate_fmu(str(fmus / "quadrotor.fmu"), stop_time=10.0, step_size=0.01, start_values=start, output=["z"])
    assert np.max(np.abs(r["z"] - 1.0)) < 1e-9


def test_motors_lag_and_hover_speed(fmus):
    r = fmpy.simulate_fmu(str(fmus / "motors.fmu"), stop_time=10.0, step_size=0.01, output_interval=0.01,
                          start_values={"T": M * G, "T_m": 0.05, "init_at_command": False},
                          output=["omega[1]", "T_real", "saturated"])
    k = int(np.argmin(np.abs(r["time"] - 0.05)))
    assert abs(r["omega[1]"][k] / HOVER - (1 - np.exp(-1))) < 1e-9
    assert abs(r["omega[1]"][-1] - HOVER) < 1e-9 and abs(r["T_real"][-1] - M * G) < 1e-9
    assert not r["saturated"].any()


def test_bad_parameter_is_an_error_not_a_crash(fmus):
    with pytest.raises(Exception, match="status 3"):
        fmpy.simulate_fmu(str(fmus / "quadrotor.fmu"), stop_time=1.0, start_values={"mass_scale": -1.0})


def test_fmpy_serialized_state_round_trip(fmus):
    from fmpy.fmi2 import FMU2Slave
    path = fmus / "quadrotor.fmu"
    md = fmpy.read_model_description(str(path))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    unzipped = fmpy.extract(str(path))
    s = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier="quadrotor", instanceName="p")
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.setReal([vr["z0"]], [1.0])
    s.enterInitializationMode()
    s.exitInitializationMode()
    s.setReal([vr[f"omega[{i}]"] for i in range(1, 5)], [HOVER + 2, HOVER - 1, HOVER + 1, HOVER - 2])

    def run(n0, n):
        out = []
        for k in range(n0, n0 + n):
            s.doStep(currentCommunicationPoint=k * 0.01, communicationStepSize=0.01)
            out.append(s.getReal([vr["x"], vr["z"], vr["psi"]]))
        return out

    run(0, 50)
    state = s.getFMUstate()
    blob = s.serializeFMUstate(state)
    first = run(50, 50)
    s.setFMUstate(s.deSerializeFMUstate(blob))
    assert run(50, 50) == first
    s.terminate()
    s.freeInstance()


def test_the_signal_fmu_is_its_sum_of_windowed_terms_in_fmpy(fmus):
    # 1 + 0.2 sin(0.5 t), plus 0.3 in [1, 2)
    start = {"offset[1]": 1.0, "amplitude[2]": 0.2, "omega[2]": 0.5, "offset[3]": 0.3, "start[3]": 1.0, "end[3]": 2.0}
    r = fmpy.simulate_fmu(str(fmus / "signal.fmu"), stop_time=3.0, step_size=0.01, output_interval=0.01, start_values=start, output=["y"])
    t = r["time"]
    want = 1.0 + 0.2 * np.sin(0.5 * t) + np.where((t >= 1.0 - 1e-9) & (t < 2.0 - 1e-9), 0.3, 0.0)
    assert len(r) == 301 and np.max(np.abs(r["y"] - want)) < 1e-12
