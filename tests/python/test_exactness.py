"""Every FMU driven through fmpy's own API as an external tool drives it:

- a state taken mid-run (after the outputs were read, as a master that records does), serialized,
  deserialized and set continues bit for bit like the uninterrupted run;
- a controller stepped `h, ..., h` and then a sliver of 1e-13 s (OMSimulator's last step when it
  set up with no stop time) ends with status OK;
- the declared dependencies hold: an output that moves when an input or parameter is perturbed
  lists it, in initialisation mode (`InitialUnknowns`) and in step mode (`Outputs`).
"""
import math

import fmpy
import pytest
from fmpy.fmi2 import FMU2Slave

from conftest import ALL_FMUS, CONTROLLER_FMUS

H = 0.01


class Fmu:
    """One unpacked FMU and its model description."""

    def __init__(self, fmus, name):
        self.name = name
        self.path = str(fmus / f"{name}.fmu")
        self.md = fmpy.read_model_description(self.path)
        self.dir = fmpy.extract(self.path)
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.outputs = [v for v in self.md.modelVariables if v.causality == "output" and v.type == "Real"]
        self.inputs = [v for v in self.md.modelVariables if v.causality == "input" and v.type == "Real"]

    def instance(self, name="i"):
        s = FMU2Slave(guid=self.md.guid, unzipDirectory=self.dir, modelIdentifier=self.name, instanceName=name)
        s.instantiate()
        return s

    def read(self, s):
        return s.getReal([v.valueReference for v in self.outputs])


def drive(f, k):
    """Deterministic inputs at step k: each Real input near its start value, moving every step
    (a vehicle drifting past the reference for the controllers, rotor speeds for the plant)."""
    values = []
    for i, v in enumerate(f.inputs):
        start = float(v.start or 0.0)
        d = 0.05 * (1.0 + abs(start)) * math.sin(0.3 * k + i)
        values.append(start + (abs(d) if v.min is not None and start + d < float(v.min) else d))
    return [v.valueReference for v in f.inputs], values


def wall_clock(v):
    """An output that is a measured wall time (a solve time): it differs from run to run."""
    return "wall time" in (v.description or "").lower() or v.name in ("solve_time", "qp_time")


def steps(f, s, first, n):
    out = []
    for k in range(first, first + n):
        if f.inputs:
            s.setReal(*drive(f, k))
        out.append(f.read(s))
        s.doStep(currentCommunicationPoint=k * H, communicationStepSize=H)
    return out


@pytest.mark.parametrize("name", ALL_FMUS)
@pytest.mark.parametrize("taken", ["after the outputs were read", "right after a step"])
def test_a_restored_state_continues_bit_for_bit(fmus, name, taken):
    f = Fmu(fmus, name)
    assert f.md.coSimulation.canGetAndSetFMUstate and f.md.coSimulation.canSerializeFMUstate
    s = f.instance()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    steps(f, s, 0, 20)
    if taken == "after the outputs were read":
        # the command for t = 0.2 s is computed (a predictive controller has solved) and kept
        if f.inputs:
            s.setReal(*drive(f, 20))
        f.read(s)
    blob = s.serializeFMUstate(s.getFMUstate())
    first = steps(f, s, 20, 30)
    s.setFMUstate(s.deSerializeFMUstate(blob))
    again = steps(f, s, 20, 30)
    for k, (a, b) in enumerate(zip(first, again)):
        moved = [v.name for v, x, y in zip(f.outputs, a, b) if x != y and not wall_clock(v)]
        assert not moved, f"{name}: {k} steps after the restore {moved[:5]} differ (e.g. {a[:4]} against {b[:4]})"
    # a fresh instance takes the serialized state too, and continues the same way
    t = f.instance("fresh")
    t.setFMUstate(t.deSerializeFMUstate(blob))
    fresh = steps(f, t, 20, 30)
    assert all(x == y or wall_clock(v) for a, b in zip(first, fresh) for v, x, y in zip(f.outputs, a, b))
    for x in (s, t):
        x.terminate()
        x.freeInstance()


@pytest.mark.parametrize("name", CONTROLLER_FMUS)
def test_a_controller_takes_omsimulators_last_sliver_of_a_step(fmus, name):
    # OMSimulator sets up with no stop time, adds t += h and ends with a step of about 1e-13 s
    f = Fmu(fmus, name)
    s = f.instance()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    t = 0.0
    for k in range(500):
        s.setReal(*drive(f, k))
        f.read(s)
        s.doStep(currentCommunicationPoint=t, communicationStepSize=H)
        t += H
    held = f.read(s)
    s.doStep(currentCommunicationPoint=t, communicationStepSize=5.0 - t)  # about 1e-13 s
    assert 0 < 5.0 - t < 1e-12
    assert f.read(s) == held, "the command holds over the sliver"
    s.doStep(currentCommunicationPoint=5.0, communicationStepSize=H)  # and stepping goes on
    assert all(math.isfinite(x) for x in f.read(s))
    s.terminate()
    s.freeInstance()


def perturbed(v, x):
    """Values of `v` other than `x` inside its declared range: small and large moves both ways
    (a dependency may hide behind a floor, e.g. the wind's V_min under a slow vehicle)."""
    lo = float(v.min) if v.min is not None else -math.inf
    hi = float(v.max) if v.max is not None else math.inf
    if v.type == "Boolean":
        return [not x]
    if v.type in ("Integer", "Enumeration"):
        return [y for y in (int(x) + 1, int(x) - 1) if lo <= y <= hi]
    moves = [s * f * (1.0 + abs(x)) for f in (0.1, 3.0) for s in (1.0, -1.0)]
    return [x + d for d in moves if lo <= x + d <= hi and x + d != 0.0]


def getter(s, v):
    return {"Real": s.getReal, "Integer": s.getInteger, "Enumeration": s.getInteger, "Boolean": s.getBoolean}[v.type]


def setter(s, v):
    return {"Real": s.setReal, "Integer": s.setInteger, "Enumeration": s.setInteger, "Boolean": s.setBoolean}[v.type]


def start_of(v):
    if v.type == "Boolean":
        return v.start in (True, "true", "1", 1)
    if v.type in ("Integer", "Enumeration"):
        return int(v.start or 0)
    return float(v.start or 0.0)


def moved_outputs(f, prepare, v, value):
    """The outputs (names) that differ between a run of `prepare` alone and one that then sets
    `v` to `value`; None when the FMU refuses that value (not a dependency question)."""
    def outputs(change):
        s = f.instance()
        try:
            prepare(s)
            if change:
                setter(s, v)([v.valueReference], [value])
            return f.read(s)
        except Exception:
            return None
        finally:
            s.freeInstance()
    base, changed = outputs(False), outputs(True)
    assert base is not None, f"{f.name}: the unperturbed outputs could not be read"
    if changed is None:
        return None
    return {o.name for o, a, b in zip(f.outputs, base, changed) if a != b}


def declared(unknowns):
    return {u.variable.name: {d.name for d in (u.dependencies or [])} for u in unknowns}


@pytest.mark.parametrize("name", ALL_FMUS)
def test_declared_dependencies_cover_what_moves_an_output(fmus, name):
    f = Fmu(fmus, name)
    initial, outputs = declared(f.md.initialUnknowns), declared(f.md.outputs)
    knowns = [v for v in f.md.modelVariables if v.causality in ("input", "parameter") and v.variability != "constant" and v.type != "String"]

    def in_initialisation(s):
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()

    def in_step_mode(s):
        in_initialisation(s)
        s.exitInitializationMode()
        for k in range(3):
            if f.inputs:
                s.setReal(*drive(f, k))
            s.doStep(currentCommunicationPoint=k * H, communicationStepSize=H)

    checked = 0
    for v in knowns:
        tried = False
        for value in perturbed(v, start_of(v)):
            moved = moved_outputs(f, in_initialisation, v, value)
            if moved is not None:
                tried = True
                missing = sorted(o for o in moved if v.name not in initial[o])
                assert not missing, f"{name}: in initialisation mode {missing} move with '{v.name}' = {value} but their InitialUnknowns do not list it"
            if v.causality == "input":
                moved = moved_outputs(f, in_step_mode, v, value)
                if moved is not None:
                    missing = sorted(o for o in moved if v.name not in outputs[o])
                    assert not missing, f"{name}: in step mode {missing} move with '{v.name}' = {value} but their Outputs dependencies do not list it"
        checked += tried
    assert checked >= len(knowns) // 2, f"{name}: only {checked} of {len(knowns)} knowns could be perturbed"
