"""Sweeps: a scenario over seeds, controllers and a parameter grid, one run per case, on a local
process pool or as Dask tasks. Every case runs in Rust (`_quadsim.run_case`) and returns the row
`quadsim sweep` writes, so the table is the CLI's, number for number.

How the FMUs reach a Dask worker:
- ``fmu_dir`` (or ``QUADSIM_FMU_DIR``, or the scenario's own folder): a path every worker sees
  (a shared file system, the same machine); the default;
- ``ship_fmus=True``: the FMU files travel with the tasks (scattered once to every worker, written
  to a temporary folder per worker and content), for workers without the files.
"""
from __future__ import annotations

import concurrent.futures
import contextlib
import hashlib
import json
import multiprocessing
import os
import sys
import tempfile
import threading
from typing import Any, Dict, Iterable, List, Mapping, Optional, Sequence, Union

from . import _quadsim

_written: Dict[str, str] = {}
_written_lock = threading.Lock()


def _fmu_folder(bundle: Dict[str, bytes]) -> str:
    """The shipped FMU files in a folder of this worker (written once per content)."""
    key = hashlib.sha256(b"".join(hashlib.sha256(bundle[k]).digest() + k.encode() for k in sorted(bundle))).hexdigest()[:16]
    with _written_lock:
        if key not in _written:
            d = os.path.join(tempfile.gettempdir(), f"quadsim-fmus-{os.getpid()}-{key}")
            os.makedirs(d, exist_ok=True)
            for name, data in bundle.items():
                path = os.path.join(d, name)
                if not os.path.exists(path):
                    tmp = path + ".part"
                    with open(tmp, "wb") as f:
                        f.write(data)
                    os.replace(tmp, path)
            _written[key] = d
        return _written[key]


def _run_one(job: Dict[str, Any], case: Dict[str, Any], bundle: Optional[Dict[str, bytes]] = None) -> List[Any]:
    """One case (a task): its row. Whatever goes wrong comes back as a failed row."""
    try:
        fmu_dir = _fmu_folder(bundle) if bundle else job["fmu_dir"]
        return json.loads(_quadsim.run_case(job["source"], job["edits"], json.dumps(case), job["grid_keys"], set=job["set"], fmu_dir=fmu_dir,
                                            controller_instance=job["controller_instance"], stop=job["stop"], jacobi=job["jacobi"]))
    except BaseException as e:  # noqa: BLE001 - a case never loses the sweep
        return _failed_row(job, case, e)


@contextlib.contextmanager
def _workers_without_main():
    """Start "spawn" workers that do not re-import the caller's ``__main__``: a worker only runs
    :func:`_run_one` of this module, so a script without an ``if __name__ == "__main__"`` guard
    does not run itself again in every worker. Python's spawn re-imports ``__main__`` from its
    ``__spec__`` or ``__file__``; both are hidden while the pool starts its processes."""
    main = sys.modules.get("__main__")
    saved = {k: getattr(main, k) for k in ("__file__", "__spec__") if main is not None and hasattr(main, k)}
    try:
        for k in saved:
            if k == "__spec__":
                main.__spec__ = None
            else:
                delattr(main, k)
        yield
    finally:
        for k, v in saved.items():
            setattr(main, k, v)


class _Progress:
    """A counter on stderr: rewritten in place on a terminal, a line per tenth otherwise."""

    def __init__(self, total: int, enabled: bool):
        self.total, self.done, self.bad, self.enabled = total, 0, 0, enabled
        self.tty = enabled and sys.stderr.isatty()

    def update(self, row: List[Any], status_column: int) -> None:
        self.done += 1
        self.bad += row[status_column] != "ok"
        if not self.enabled:
            return
        text = f"sweep: {self.done}/{self.total} runs, {self.bad} not ok"
        if self.tty:
            sys.stderr.write("\r" + text + ("\n" if self.done == self.total else ""))
        elif self.done == self.total or self.done % max(1, self.total // 10) == 0:
            sys.stderr.write(text + "\n")
        sys.stderr.flush()


def sweep(
    scenario,
    seeds: Iterable[int] = (0,),
    controllers: Sequence[str] = (),
    grid: Optional[Mapping[str, Sequence[Union[int, float, bool]]]] = None,
    client=None,
    fmu_dir: Optional[Union[str, os.PathLike]] = None,
    set: Optional[Mapping[str, Union[int, float, bool]]] = None,
    jobs: Optional[int] = None,
    progress: bool = True,
    ship_fmus: bool = False,
    controller_instance: str = "ctrl",
    stop: Optional[float] = None,
    jacobi: bool = False,
):
    """Run ``scenario`` for every combination of ``controllers`` (swapped into the instance
    ``ctrl``), ``grid`` (``{"ctrl.q_x": [1, 2], ...}``, each key as ``--set`` takes it) and
    ``seeds``, and return one row per run as a pandas DataFrame with the columns of
    ``quadsim sweep`` (scenario, controller, seed, the grid's parameters, status, the metrics,
    reason), in that order.

    ``client=None`` runs on a local process pool of ``jobs`` processes (default: the cores); a
    ``dask.distributed.Client`` makes each run a Dask task. A run that fails is a row with status
    ``failed`` and its reason, never a lost sweep. ``progress`` writes a counter to stderr.
    """
    import pandas as pd

    from . import Scenario, _as_scenario, _settings

    scn: Scenario = _as_scenario(scenario)
    grid_list = [[k, list(v)] for k, v in (grid or {}).items()]
    grid_keys = [k for k, _ in grid_list]
    cases = json.loads(_quadsim.sweep_cases(list(controllers), json.dumps(grid_list), [int(s) for s in seeds]))
    columns = _quadsim.sweep_columns(grid_keys)
    probe = controllers[0] if controllers else None
    where = _quadsim.locate_fmus(scn._source, json.dumps(scn._edits), os.fspath(fmu_dir) if fmu_dir is not None else None, probe, controller_instance)
    job = {
        "name": scn.name, "source": scn._source, "edits": json.dumps(scn._edits), "grid_keys": grid_keys, "set": _settings("set", set or {}),
        "fmu_dir": where, "controller_instance": controller_instance, "stop": stop, "jacobi": jacobi,
    }
    status_column = 3 + len(grid_keys)
    rows: List[Optional[List[Any]]] = [None] * len(cases)
    bar = _Progress(len(cases), progress)
    if client is None:
        workers = jobs or os.cpu_count() or 1
        with _workers_without_main(), concurrent.futures.ProcessPoolExecutor(max_workers=workers, mp_context=multiprocessing.get_context("spawn")) as pool:
            futures = {pool.submit(_run_one, job, c): i for i, c in enumerate(cases)}
            for f in concurrent.futures.as_completed(futures):
                rows[futures[f]] = f.result()
                bar.update(rows[futures[f]], status_column)
    else:
        from dask.distributed import as_completed

        bundle = None
        if ship_fmus:
            if where is None:
                raise _quadsim.ScenarioError("ship_fmus needs the FMU folder (fmu_dir= or QUADSIM_FMU_DIR)")
            files = {n: open(os.path.join(where, n), "rb").read() for n in sorted(os.listdir(where)) if n.endswith(".fmu")}
            [bundle] = client.scatter([files], broadcast=True)
        futures = [client.submit(_run_one, job, c, bundle, pure=False, key=f"quadsim-case-{os.getpid()}-{id(cases)}-{i}") for i, c in enumerate(cases)]
        index = {f.key: i for i, f in enumerate(futures)}
        for f in as_completed(futures):
            i = index[f.key]
            try:
                rows[i] = f.result()
            except BaseException as e:  # noqa: BLE001 - a lost worker is a failed row
                rows[i] = _failed_row(job, cases[i], e)
            bar.update(rows[i], status_column)
    frame = pd.DataFrame(rows, columns=columns)
    return frame


def _failed_row(job: Dict[str, Any], case: Dict[str, Any], e: BaseException) -> List[Any]:
    """The row of a case whose task itself failed (the run's own failures are rows from Rust)."""
    n = len(_quadsim.sweep_columns(job["grid_keys"]))
    row: List[Any] = [None] * n
    row[0], row[1], row[2] = job["name"], case.get("controller") or "", case["seed"]
    for i, (_, v) in enumerate(case.get("set", [])):
        row[3 + i] = float(v)
    row[3 + len(job["grid_keys"])] = "failed"
    row[-1] = f"{type(e).__name__}: {e}"
    return row
