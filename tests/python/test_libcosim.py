"""libcosimpy 0.0.6 (libcosim, the OSP master) loads and steps every FMU."""
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave
import fmpy
import pytest

from conftest import EXPECTED_FMUS, HOVER, SENSING_FMUS


def vrs(path):
    return {v.name: v.valueReference for v in fmpy.read_model_description(str(path)).modelVariables}


@pytest.mark.parametrize("name", EXPECTED_FMUS + SENSING_FMUS)
def test_libcosim_loads_and_steps(fmus, name):
    path = fmus / f"{name}.fmu"
    ex = CosimExecution.from_step_size(step_size=10_000_000)  # 10 ms in ns
    idx = ex.add_local_slave(CosimLocalSlave(fmu_path=str(path), instance_name=name))
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    v = vrs(path)
    if name == "quadrotor":
        ex.real_initial_value(idx, v["z0"], 1.0)
        for i in range(1, 5):
            ex.real_initial_value(idx, v[f"omega[{i}]"], HOVER)
        watch = [v["z"], v["x"]]
    elif name == "motors":
        ex.real_initial_value(idx, v["T"], 4.765716)
        watch = [v["omega[1]"], v["T_real"]]
    elif name == "sensors":
        # at rest and level: the accelerometer reads +g on z, the gyroscope its bias and noise
        ex.real_initial_value(idx, v["z"], 2.0)
        watch = [v["acc_z"], v["gyro_x"], v["gyro_bias_x"], v["pos_z"]]
    elif name == "estimator":
        # perfect measurements of a vehicle at rest at z = 2 m: the estimate stays there
        ex.real_initial_value(idx, v["pos_z"], 2.0)
        watch = [v["z"], v["vz"], v["nis"]]
    else:
        ex.integer_initial_value(idx, v["airspeed_mode"], 1)
        ex.real_initial_value(idx, v["airspeed"], 10.0)
        watch = [v["V_c"], v["gust_u"], v["sigma_w"]]
    assert ex.step(step_count=1000)
    values = obs.last_real_values(idx, watch)
    assert ex.status().current_time == 10_000_000_000
    if name == "quadrotor":
        assert abs(values[0] - 1.0) < 1e-9 and abs(values[1]) < 1e-12, values
    elif name == "motors":
        assert abs(values[0] - HOVER) < 1e-9 and abs(values[1] - 4.765716) < 1e-12, values
    elif name == "estimator":
        assert abs(values[0] - 2.0) < 1e-6 and abs(values[1]) < 1e-6 and values[2] < 22.458, values
    elif name == "sensors":
        assert abs(values[0] - 9.806) < 0.5, values  # g, the turn-on bias (20 mg) and noise
        assert abs(values[1] - values[2]) < 0.02, values  # bias plus 2.4 mrad/s of noise per sample
        assert abs(values[3] - 2.0) < 0.005, values  # 0.5 mm of pose noise
    else:
        # Default W20 = 7.7 m/s at 20 m: sigma_w = 0.77 m/s; the gust is live and bounded.
        assert values[0] == 10.0 and abs(values[2] - 0.77) < 1e-12, values
        assert 0.0 < abs(values[1]) < 5 * 1.4, values
