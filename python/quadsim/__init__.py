"""quadsim: the quadrotor co-simulation master from Python.

The Rust master (the same code as the ``quadsim`` command) through PyO3, no subprocesses::

    import quadsim
    quadsim.scenarios()                       # the built-in scenarios
    s = quadsim.load("default")               # or a TOML file, or an SSP archive
    s.set_parameter("wind.W20", 8.0)          # edit: parameters, inputs, stop, seed, controller
    r = quadsim.run(s, controller="nmpc")     # releases the GIL while it steps
    r.metrics["prmse_cm"], r.status           # the keys of metrics.json
    r.frame()                                 # pandas DataFrame: time index, instance.variable columns
    quadsim.sweep("default", seeds=range(8), controllers=["pid", "ibc"])  # local process pool
    quadsim.sweep(..., client=dask_client)    # one Dask task per run

Errors raise :class:`QuadsimError` (:class:`ScenarioError` for the scenario and the settings,
:class:`RunError` for the run) with the master's one-line messages. A lost vehicle is not an
exception: ``result.status`` is ``"lost"`` (and ``result.ok`` is False), as in metrics.json.

The FMUs: ``fmu_dir=``, else ``QUADSIM_FMU_DIR``, else the scenario's own folder, else ``fmus/``
in the current directory (build them with ``cargo build --release && target/release/quadsim
pack --out fmus``).
"""
from __future__ import annotations

import json
import math
import os
import shutil
import tempfile
from typing import Any, Dict, List, Mapping, Optional, Sequence, Union

from . import _quadsim
from ._quadsim import QuadsimError, RunError, ScenarioError

__all__ = ["Scenario", "Result", "scenarios", "load", "run", "sweep", "QuadsimError", "ScenarioError", "RunError", "__version__"]


def _settings(what: str, values: Mapping[str, Any]) -> str:
    """``values`` as JSON for the Rust layer; a non-finite number is refused here, by name (JSON
    has no NaN or infinity)."""
    for k, v in values.items():
        if isinstance(v, float) and not math.isfinite(v):
            raise ScenarioError(f"{what} '{k}' = {v} is not a finite number")
    return json.dumps(dict(values))
__version__: str = _quadsim.__version__

Number = Union[int, float, bool]


def scenarios() -> List[str]:
    """The names of the built-in scenarios (``quadsim scenarios``)."""
    return _quadsim.scenarios()


def _source(name_or_path: Union[str, os.PathLike]) -> str:
    s = os.fspath(name_or_path)
    if s in scenarios():
        return s
    return os.path.abspath(s) if os.path.exists(s) else s


class Scenario:
    """A scenario and the edits made to it. It pickles as its source and its edits, which is how
    it travels to a process pool or a Dask worker (a file scenario by its absolute path: the
    workers must see the same file system, or use a built-in)."""

    def __init__(self, source: str, edits: Optional[List[Dict[str, Any]]] = None):
        self._source = source
        self._edits: List[Dict[str, Any]] = list(edits or [])
        self._info = self._describe()

    def _describe(self) -> Dict[str, Any]:
        return json.loads(_quadsim.describe(self._source, json.dumps(self._edits)))

    def _edit(self, edit: Dict[str, Any]) -> "Scenario":
        self._edits.append(edit)
        try:
            self._info = self._describe()
        except QuadsimError:
            self._edits.pop()
            raise
        return self

    def __reduce__(self):
        return (Scenario, (self._source, self._edits))

    def __repr__(self) -> str:
        return f"Scenario({self.name!r}, {self.stop - self.start:g} s, instances {self.instances}, {len(self._edits)} edits)"

    # --- what it is (read from the Rust description; stop and seed can be assigned)
    def _field(key: str, doc: str, op: Optional[str] = None, cast=None):
        def get(self):
            return self._info[key]

        def put(self, value):
            self._edit({"op": op, "value": cast(value)})

        return property(get, put if op else None, doc=doc)

    name: str = _field("name", "The scenario's name.")
    description: str = _field("description", "What the scenario is.")
    start: float = _field("start", "Start time (s).")
    stop: float = _field("stop", "Stop time (s); assign to change it.", "stop", float)
    step: float = _field("step", "Communication step (s).")
    seed: int = _field("seed", "Seed of the random signals and of every FMU parameter named ``seed``; assign to change.", "seed", int)
    del _field

    @property
    def instances(self) -> List[str]:
        return [i["name"] for i in self._info["instances"]]

    @property
    def controllers(self) -> List[str]:
        """The controllers the scenario compares (empty: any)."""
        return list(self._info["controllers"])

    @property
    def controller(self) -> Optional[str]:
        """The FMU in the instance ``ctrl`` (its file's name without ``.fmu``); assign to swap."""
        for i in self._info["instances"]:
            if i["name"] == "ctrl":
                return os.path.splitext(os.path.basename(i["path"]))[0]
        return None

    @controller.setter
    def controller(self, name: str) -> None:
        self._edit({"op": "controller", "instance": "ctrl", "name": name})

    @property
    def parameters(self) -> Dict[str, Number]:
        """The parameters the scenario sets: ``instance.name`` for an instance's own, the bare
        name for a scenario-wide one (set on every instance that has it)."""
        p: Dict[str, Number] = dict(self._info["parameters"])
        for i in self._info["instances"]:
            for k, v in {**i["parameters_if_present"], **i["parameters"]}.items():
                p[f"{i['name']}.{k}"] = v
        return p

    def set_parameter(self, name: str, value: Number) -> "Scenario":
        """Set ``instance.name`` (or a bare name, on every instance that has it); returns the
        scenario. An unknown instance, or (when the FMUs can be found, as a run looks for them) a
        name that is not a parameter or input of the instance's FMU, raises
        :class:`ScenarioError` here; anything else is checked when the run compiles."""
        _settings("parameter", {name: value})
        return self._edit({"op": "parameter", "name": name, "value": value})

    @property
    def inputs(self) -> Dict[str, Any]:
        """The master-driven inputs: ``instance.input`` -> signal (a dict, or a list of dicts
        that add), as in a scenario file's ``[[input]]``."""
        return {i["to"]: i["signal"] for i in self._info["inputs"]}

    def set_input(self, to: str, signal: Union[Mapping[str, Any], Sequence[Mapping[str, Any]]]) -> "Scenario":
        """Drive ``instance.input`` by a signal, e.g. ``{"kind": "step", "value": 2.5, "start":
        15, "end": 18}`` (kinds: constant, step, sine, table, random; a list adds them)."""
        sig = [dict(s) for s in signal] if isinstance(signal, (list, tuple)) else dict(signal)
        return self._edit({"op": "input", "to": to, "signal": sig})

    def toml(self) -> str:
        """The source scenario merged with its bases (before the edits)."""
        return self._info["toml"]


def load(name_or_path: Union[str, os.PathLike]) -> Scenario:
    """A built-in scenario by name, a scenario TOML file, or an SSP archive (``.ssp``)."""
    return Scenario(_source(name_or_path))


class Result:
    """One run: ``metrics`` (the dict of metrics.json), ``frame()``, ``to_csv()``, ``out`` (the
    folder with results.csv, columns.json and metrics.json; a temporary one unless ``out=`` was
    given, removed with this object)."""

    def __init__(self, metrics: Dict[str, Any], out: str, temporary: bool):
        self.metrics = metrics
        self.out = out
        self._temporary = temporary

    def __del__(self):
        if getattr(self, "_temporary", False):
            shutil.rmtree(self.out, ignore_errors=True)

    def __repr__(self) -> str:
        m = self.metrics
        status = m.get("status", "?")
        shown = status.upper() if status != "ok" else status
        if status == "ok" and m.get("verdict"):
            shown = f"ok, {m['verdict']}"
        reason = f": {m.get('status_reason')}" if m.get("status_reason") else ""
        prmse = m.get("prmse_cm")
        figure = f"PRMSE {prmse:.3f} cm" if isinstance(prmse, (int, float)) else "no PRMSE"
        return f"Result({m.get('scenario')!r}, status {shown}{reason}, {figure})"

    @property
    def status(self) -> str:
        """``ok``, ``lost`` or ``failed``."""
        return self.metrics["status"]

    @property
    def ok(self) -> bool:
        return self.status == "ok"

    @property
    def verdict(self) -> str | None:
        """``tracks`` (within the scenario's tracking bounds), ``degraded`` (ok, outside them),
        ``lost`` or ``failed``; None for an ok run without a position to judge."""
        return self.metrics.get("verdict")

    def frame(self):
        """results.csv as a pandas DataFrame: ``time`` as the index, ``instance.variable`` columns
        (the numbers of the CSV, which round-trip exactly)."""
        import pandas as pd

        header, columns = _quadsim.read_csv(os.path.join(self.out, "results.csv"))
        df = pd.DataFrame({h: c for h, c in zip(header[1:], columns[1:])}, index=pd.Index(columns[0], name="time"))
        return df

    def to_csv(self, path: Union[str, os.PathLike]) -> None:
        """Copy results.csv (byte for byte) to ``path``."""
        shutil.copyfile(os.path.join(self.out, "results.csv"), os.fspath(path))


def _as_scenario(scenario: Union[Scenario, str, os.PathLike]) -> Scenario:
    return scenario if isinstance(scenario, Scenario) else load(scenario)


def run(
    scenario: Union[Scenario, str, os.PathLike] = "default",
    controller: Optional[str] = None,
    seed: Optional[int] = None,
    set: Optional[Mapping[str, Number]] = None,
    fmu_dir: Optional[Union[str, os.PathLike]] = None,
    out: Optional[Union[str, os.PathLike]] = None,
    stop: Optional[float] = None,
    jacobi: bool = False,
    isolate: bool = False,
    call_timeout: Optional[float] = None,
) -> Result:
    """Run a scenario as ``quadsim run`` does (the same results.csv and metrics.json).

    ``controller`` swaps ``<name>.fmu`` into the instance ``ctrl``; ``set`` maps
    ``instance.variable`` (or a bare name) to a value; ``out`` keeps the files in a folder.
    Raises :class:`ScenarioError` for a bad scenario or setting, :class:`RunError` when the run
    cannot start or fails part-way (then ``error.result`` holds what was computed). The GIL is
    released while the run steps, so runs in threads proceed in parallel. FMUs this project did
    not build run in a process of their own (``isolate=True``: every FMU), so one that crashes
    or hangs (``call_timeout`` seconds per call, default 30) raises RunError and the
    interpreter goes on.
    """
    scn = _as_scenario(scenario)
    temporary = out is None
    folder = tempfile.mkdtemp(prefix="quadsim-") if temporary else os.fspath(out)
    os.makedirs(folder, exist_ok=True)
    try:
        metrics, error = _quadsim.run(
            scn._source, json.dumps(scn._edits), folder, controller=controller, seed=seed, set=_settings("set", set or {}),
            fmu_dir=os.fspath(fmu_dir) if fmu_dir is not None else None, stop=stop, jacobi=jacobi,
            isolate=isolate, call_timeout=call_timeout,
        )
    except BaseException:
        if temporary:
            shutil.rmtree(folder, ignore_errors=True)
        raise
    result = Result(json.loads(metrics), folder, temporary)
    if error is not None:
        e = RunError(error)
        e.result = result
        raise e
    return result


from ._sweep import sweep  # noqa: E402
