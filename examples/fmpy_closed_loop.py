"""The bundle from Python: fmpy loads the packed FMUs and a plain Gauss-Seidel loop connects
plant + motors + Dryden wind + a controller of your choice on the helix. It is the built-in
`default` scenario (same FMUs, parameters, connections and call sequence as
`quadsim run default --controller NAME`), so both give the same numbers (the interop test checks
them to 1e-12).

    python examples/fmpy_closed_loop.py FMU_DIR [--controller pid] [--stop 30] [--csv out.csv] [--plot out.png]
    python examples/fmpy_closed_loop.py FMU_DIR --bench SECONDS [--repeat 3]     # timing (quadsim bench)

FMU_DIR is where `quadsim pack --out DIR` put the FMUs. `--plot` needs matplotlib.

Gauss-Seidel by feedthrough: at each communication point the plant's outputs (no feedthrough)
go to the wind and the controller, their outputs (feedthrough) to the plant and the motors, the
motors' rotor speeds to the plant; then every FMU steps. The controller therefore acts on the
current state without a step of delay. A Jacobi master (libcosim) steps every FMU on the previous
outputs instead: one step of delay per connection.
"""
import argparse
import csv
import pathlib
import sys
import time

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

STATE = ["x", "y", "z", "vx", "vy", "vz", "qw", "qx", "qy", "qz", "phi", "theta", "psi",
         "phi_dot", "theta_dot", "psi_dot", "p", "q", "r"]
WRENCH = ["T", "tau_x", "tau_y", "tau_z"]
ROTORS = [f"omega[{i}]" for i in range(1, 5)]
WIND = ["wind_vx", "wind_vy", "wind_vz", "wind_p", "wind_q", "wind_r"]
WIND_IN = ["z", "vx", "vy", "vz"]

# the parameters of master/scenarios/default.toml (with its bases loop, rotor-speeds and wind:
# `quadsim scenarios --show default`); every other parameter is the FMUs' default, which comes
# from the one vehicle description (rotor limits 0..280 rad/s for the motors and the controller)
PARAMETERS = {
    "plant": {"K_x": 0.2, "K_y": 0.2, "K_z": 0.2},
    "motors": {},
    "wind": {"seed": 1, "W20": 5.0, "altitude_from_input": True},
    "ctrl": {"trajectory": 1, "K_x": 0.2, "K_y": 0.2, "K_z": 0.2},
}
FILES = {"plant": "quadrotor.fmu", "motors": "motors.fmu", "wind": "dryden_wind.fmu", "ctrl": "pid.fmu"}


def files(controller="pid"):
    """The FMU files with `controller` (ibc, smc, dsmc, pid, nmpc, psmc, qnmpc) in the loop."""
    return {**FILES, "ctrl": f"{controller}.fmu"}


class Instance:
    def __init__(self, fmu_dir, name, file):
        path = str(pathlib.Path(fmu_dir) / file)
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


def run(fmu_dir, stop=30.0, h=0.01, record=True, controller="pid"):
    """Returns (times, {"instance.variable": [values]}, step-loop seconds), the series like
    quadsim's results.csv."""
    inst = {n: Instance(fmu_dir, n, f) for n, f in files(controller).items()}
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
    # quadsim's grid: t_n counted in whole nanoseconds, each step ending exactly on t_(n+1)
    h_ns = round(h * 1e9)
    for n in range(n_steps + 1):
        t, t_next = n * h_ns / 1e9, (n + 1) * h_ns / 1e9
        exchange()
        if record:
            times.append(t)
            for i, vrs, cols in rec_vr:
                for c, x in zip(cols, i.slave.getReal(vrs)):
                    series[c].append(x)
        if n == n_steps:
            break
        for s in slaves:
            s.doStep(currentCommunicationPoint=t, communicationStepSize=t_next - t)
    loop_seconds = time.perf_counter() - t_start
    for i in inst.values():
        i.slave.terminate()
        i.slave.freeInstance()
    return times, series, loop_seconds


def position_errors(series):
    """|xi_d - xi| per sample (m)."""
    return [sum((series[f"plant.{a}"][k] - series[f"ctrl.{a}_ref"][k]) ** 2 for a in "xyz") ** 0.5
            for k in range(len(series["plant.x"]))]


def lost_at(times, series, error_m=1.0, duration_s=2.0):
    """quadsim's loss criterion: the time from which the position error stayed above `error_m`
    for `duration_s` (None: not lost)."""
    since = None
    for t, e in list(zip(times, position_errors(series)))[1:]:
        if e > error_m:
            since = t if since is None else since
            if t - since >= duration_s - 1e-9:
                return since
        else:
            since = None
    return None


def prmse_cm(series):
    """PRMSE over k = 1..n (the sample at t0 is not counted), as quadsim's metrics.json."""
    e = position_errors(series)[1:]
    return 100 * (sum(x * x for x in e) / len(e)) ** 0.5


def write_csv(path, times, series):
    cols = list(series)
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time"] + cols)
        for k, t in enumerate(times):
            w.writerow([repr(t)] + [repr(series[c][k]) for c in cols])


def plot(path, times, series):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("plot: matplotlib is not installed (pip install matplotlib); skipped", file=sys.stderr)
        return False
    fig, axes = plt.subplots(4, 1, figsize=(9, 10), sharex=True)
    for ax, a in zip(axes[:3], "xyz"):
        ax.plot(times, series[f"plant.{a}"], label=a)
        ax.plot(times, series[f"ctrl.{a}_ref"], "k--", lw=0.8, label="reference")
        ax.set_ylabel(f"{a} (m)")
        ax.legend(loc="upper right")
    axes[3].plot(times, series["ctrl.T"], label="T (N)")
    axes[3].set_ylabel("thrust (N)")
    axes[3].set_xlabel("t (s)")
    fig.tight_layout()
    fig.savefig(path)
    return True


def main(argv=None):
    ap = argparse.ArgumentParser(description="plant + motors + wind + a controller, with fmpy (the default scenario)")
    ap.add_argument("fmu_dir")
    ap.add_argument("--controller", default="pid")
    ap.add_argument("--stop", type=float, default=30.0)
    ap.add_argument("--csv")
    ap.add_argument("--plot")
    ap.add_argument("--bench", type=float, metavar="SECONDS", help="time the loop over SECONDS of simulation instead")
    ap.add_argument("--repeat", type=int, default=3)
    a = ap.parse_args(argv)
    if a.bench is not None:
        best = min(run(a.fmu_dir, stop=a.bench, record=False, controller=a.controller)[2] for _ in range(max(1, a.repeat)))
        steps = round(a.bench / 0.01)
        print(f"fmpy_loop_seconds {best:.6f}")
        print(f"fmpy_us_per_step {best / steps * 1e6:.3f}")
        return
    times, series, seconds = run(a.fmu_dir, stop=a.stop, controller=a.controller)
    p = prmse_cm(series)
    worst = max(position_errors(series)[1:], default=0.0)
    lost = lost_at(times, series)
    status = "ok" if lost is None else f"LOST (position error above 1 m for 2 s from t = {lost:.2f} s)"
    print(f"{a.controller}: {len(times)} samples, {a.stop} s in {seconds:.2f} s; status {status}; PRMSE {p:.3f} cm, worst error {worst:.3f} m")
    if a.csv:
        write_csv(a.csv, times, series)
        print(f"wrote {a.csv}")
    if a.plot and plot(a.plot, times, series):
        print(f"wrote {a.plot}")


if __name__ == "__main__":
    main()
