#!/usr/bin/env python3
"""A Monte-Carlo sweep on a Dask cluster: the `default` loop over seeds and controllers, one Dask
task per run, the metrics table as a pandas DataFrame (and a CSV).

    python examples/dask_sweep.py --seeds 50 --controllers pid,ibc          # a LocalCluster
    python examples/dask_sweep.py --scheduler tcp://host:8786 --ship-fmus   # any scheduler

Every worker needs the `quadsim` package (`pip install ./python`). The FMUs either sit in a
folder every worker sees (`--fmu-dir`, the default `fmus/` or QUADSIM_FMU_DIR) or travel with the
tasks (`--ship-fmus`). On a Slurm cluster, start the workers with dask-jobqueue (README, "Python").
"""
import argparse
import time

import quadsim


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenario", default="default")
    ap.add_argument("--seeds", type=int, default=20, help="seeds 0..N-1")
    ap.add_argument("--controllers", default="pid,ibc", help="comma-separated, '' for the scenario's own")
    ap.add_argument("--grid", action="append", default=[], metavar="NAME=V1,V2", help="a parameter grid axis (repeatable)")
    ap.add_argument("--stop", type=float, default=None, help="stop time (s), overriding the scenario's")
    ap.add_argument("--scheduler", default=None, help="a Dask scheduler address (default: a LocalCluster)")
    ap.add_argument("--workers", type=int, default=2, help="LocalCluster worker processes")
    ap.add_argument("--fmu-dir", default=None)
    ap.add_argument("--ship-fmus", action="store_true", help="send the FMU files with the tasks")
    ap.add_argument("--out", default="results/dask_sweep.csv")
    ap.add_argument("--compare-cli", metavar="QUADSIM", default=None,
                    help="also run the same sweep with `QUADSIM sweep --jobs WORKERS` and print the Dask path's overhead per run")
    a = ap.parse_args()

    from dask.distributed import Client, LocalCluster

    if a.scheduler:
        client = Client(a.scheduler)
    else:
        client = Client(LocalCluster(n_workers=a.workers, threads_per_worker=1, processes=True))
    grid = {}
    for g in a.grid:
        k, vs = g.split("=", 1)
        grid[k] = [float(v) for v in vs.split(",")]
    t0 = time.perf_counter()
    df = quadsim.sweep(a.scenario, seeds=range(a.seeds), controllers=[c for c in a.controllers.split(",") if c], grid=grid, client=client,
                       fmu_dir=a.fmu_dir, ship_fmus=a.ship_fmus, stop=a.stop)
    dt = time.perf_counter() - t0
    import os
    os.makedirs(os.path.dirname(a.out) or ".", exist_ok=True)
    df.to_csv(a.out, index=False)
    print(df.groupby(["controller", "status"]).prmse_cm.describe())
    print(f"{len(df)} runs in {dt:.2f} s on {len(client.scheduler_info()['workers'])} workers; wrote {a.out}")
    if a.compare_cli:
        import subprocess
        cmd = [a.compare_cli, "sweep", a.scenario, "--seeds", f"0..{a.seeds}", "--jobs", str(a.workers), "--quiet", "--out", a.out + ".cli.csv"]
        if a.controllers:
            cmd += ["--controllers", a.controllers]
        for g in a.grid:
            cmd += ["--grid", g]
        if a.stop is not None:
            cmd += ["--stop", str(a.stop)]
        if a.fmu_dir:
            cmd += ["--fmu-dir", a.fmu_dir]
        t1 = time.perf_counter()
        r = subprocess.run(cmd, capture_output=True, text=True)
        cli = time.perf_counter() - t1
        if r.returncode != 0:
            raise SystemExit(r.stderr)
        n = len(df)
        print(f"quadsim sweep --jobs {a.workers}: {cli:.2f} s; Dask ({a.workers} workers): {dt:.2f} s; "
              f"overhead of the Dask path {1000 * (dt - cli) / n:.2f} ms per run ({1000 * dt / n:.2f} vs {1000 * cli / n:.2f} ms per run, ratio {dt / cli:.2f})")
    bad = df[df.status != "ok"]
    client.close()
    if len(bad):
        print(bad[["controller", "seed", "status", "reason"]].to_string())
        raise SystemExit(f"{len(bad)} of {len(df)} runs did not end ok")


if __name__ == "__main__":
    main()
