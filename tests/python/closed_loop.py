"""The default closed loop (plant + motors + Dryden wind + PID on the helix) driven by fmpy's
FMU2Slave in a plain Python Gauss-Seidel loop: the same FMUs, parameters, connections and call
sequence as `quadsim run default`, so both give the same numbers.

Used by the interop test (results equal to 1e-12) and by `quadsim bench --python` (timing).
Run it directly to time it:  python closed_loop.py FMU_DIR [SECONDS]
"""
import sys
import time
import pathlib

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

STATE = ["x", "y", "z", "vx", "vy", "vz", "qw", "qx", "qy", "qz", "phi", "theta", "psi",
         "phi_dot", "theta_dot", "psi_dot", "p", "q", "r"]
WRENCH = ["T", "tau_x", "tau_y", "tau_z"]
ROTORS = [f"omega[{i}]" for i in range(1, 5)]
WIND = ["wind_vx", "wind_vy", "wind_vz", "wind_p", "wind_q", "wind_r"]
WIND_IN = ["z", "vx", "vy", "vz"]

# the parameters of master/scenarios/default.toml
PARAMETERS = {
    "plant": {"Kx": 0.2, "Ky": 0.2, "Kz": 0.2},
    "motors": {},
    "wind": {"seed": 1, "W20": 5.0, "altitude_from_input": True},
    "ctrl": {"trajectory": 1, "K_x": 0.2, "K_y": 0.2, "K_z": 0.2, "T_max": 7.5, "tau_max_xy": 0.3, "tau_max_z": 0.03},
}
FILES = {"plant": "quadrotor.fmu", "motors": "motors.fmu", "wind": "dryden_wind.fmu", "ctrl": "pid.fmu"}


class Instance:
    def __init__(self, fmu_dir, name):
        path = str(pathlib.Path(fmu_dir) / FILES[name])
        self.md = read_model_description(path)
        self.dir = extract(path)
        self.slave = FMU2Slave(guid=self.md.guid, unzipDirectory=self.dir,
                               modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.name = name

    def vr(self, names):
        return [self.vars[n].valueReference for n in names]

    def set_parameters(self, params):
        for k, v in params.items():
            var = self.vars[k]
            if var.type == "Real":
                self.slave.setReal([var.valueReference], [float(v)])
            elif var.type == "Integer":
                self.slave.setInteger([var.valueReference], [int(v)])
            else:
                self.slave.setBoolean([var.valueReference], [bool(v)])


def run(fmu_dir, stop=30.0, h=0.01, record=True):
    """Returns (times, {"instance.variable": [values]}, step-loop seconds), the series like
    quadsim's results.csv."""
    inst = {n: Instance(fmu_dir, n) for n in FILES}
    plant, motors, wind, ctrl = inst["plant"], inst["motors"], inst["wind"], inst["ctrl"]
    for i in inst.values():
        i.slave.instantiate()
        i.set_parameters(PARAMETERS[i.name])
    for i in inst.values():
        i.slave.setupExperiment(startTime=0.0, stopTime=stop)
        i.slave.enterInitializationMode()

    p_state, c_state = plant.vr(STATE), ctrl.vr(STATE)
    p_wind_out, w_in = plant.vr(WIND_IN), wind.vr(WIND_IN)
    w_out, p_wind_in = wind.vr(WIND), plant.vr(WIND)
    c_wrench, m_wrench = ctrl.vr(WRENCH), motors.vr(WRENCH)
    m_rotors, p_rotors = motors.vr(ROTORS), plant.vr(ROTORS)
    # recorded: the metric columns of the default scenario
    rec = [("plant", ["x", "y", "z", "phi", "theta", "psi"]),
           ("ctrl", ["x_ref", "y_ref", "z_ref", "phi_d", "theta_d", "psi_d"] + WRENCH)]
    rec_vr = [(inst[n], inst[n].vr(names), [f"{n}.{v}" for v in names]) for n, names in rec]
    times, series = [], {c: [] for _, _, cols in rec_vr for c in cols}

    def exchange():
        # Gauss-Seidel by feedthrough: plant outputs (no feedthrough), then wind and
        # controller (feedthrough from the plant), then motors (feedthrough from the controller)
        s = plant.slave.getReal(p_state)
        wind.slave.setReal(w_in, plant.slave.getReal(p_wind_out))
        ctrl.slave.setReal(c_state, s)
        plant.slave.setReal(p_wind_in, wind.slave.getReal(w_out))
        motors.slave.setReal(m_wrench, ctrl.slave.getReal(c_wrench))
        plant.slave.setReal(p_rotors, motors.slave.getReal(m_rotors))

    exchange()
    for i in inst.values():
        i.slave.exitInitializationMode()
    n_steps = round(stop / h)
    slaves = [plant.slave, motors.slave, wind.slave, ctrl.slave]
    t_start = time.perf_counter()
    for n in range(n_steps + 1):
        t = n * h
        exchange()
        if record:
            times.append(t)
            for i, vrs, cols in rec_vr:
                for c, x in zip(cols, i.slave.getReal(vrs)):
                    series[c].append(x)
        if n == n_steps:
            break
        for s in slaves:
            s.doStep(currentCommunicationPoint=t, communicationStepSize=h)
    loop_seconds = time.perf_counter() - t_start
    for i in inst.values():
        i.slave.terminate()
        i.slave.freeInstance()
    return times, series, loop_seconds


if __name__ == "__main__":
    d = sys.argv[1]
    seconds = float(sys.argv[2]) if len(sys.argv) > 2 else 60.0
    repeat = int(sys.argv[3]) if len(sys.argv) > 3 else 3
    best = None
    for _ in range(repeat):
        dt = run(d, stop=seconds, record=False)[2]
        best = dt if best is None else min(best, dt)
    steps = round(seconds / 0.01)
    print(f"fmpy_loop_seconds {best:.6f}")
    print(f"fmpy_us_per_step {best / steps * 1e6:.3f}")
