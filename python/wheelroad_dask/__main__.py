"""python -m wheelroad_dask SPEC.json --scheduler ADDRESS|local --workers N --out results.csv [--histories DIR]"""

import argparse
import sys


def main(argv=None):
    p = argparse.ArgumentParser(
        prog="python -m wheelroad_dask",
        description="Run a wheelroad sweep SPEC (FMU SPECs) on a Dask cluster; the table of `wheelroad sweep`.",
    )
    p.add_argument("spec", help="the SPEC (JSON, docs/sweep.md)")
    p.add_argument("--scheduler", default="local", help="a scheduler address (tcp://host:8786) or 'local' (a LocalCluster)")
    p.add_argument("--workers", type=int, default=None, help="LocalCluster: worker processes (default: one per core)")
    p.add_argument("--out", default=None, help="write the table (CSV) here instead of standard output")
    p.add_argument("--histories", default=None,
                   help="also write each run's time history (time and the outputs, CSV) into this folder: run-<N>.csv")
    a = p.parse_args(argv)

    from . import SpecError, prepare_histories, read_spec, sweep, table_csv

    try:
        spec = read_spec(a.spec)
    except (SpecError, OSError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    if a.workers is not None and a.workers < 1:
        print(f"error: --workers {a.workers}: give at least 1 worker process", file=sys.stderr)
        return 2
    if a.histories is not None:
        try:
            prepare_histories(a.histories)  # before the cluster starts
        except SpecError as e:
            print(f"error: {e}", file=sys.stderr)
            return 2
    from dask.distributed import Client, LocalCluster

    def progress(done, total):
        if sys.stderr.isatty():
            print(f"\r{done}/{total} runs", end="", file=sys.stderr, flush=True)

    try:
        if a.scheduler == "local":
            with LocalCluster(n_workers=a.workers, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
                    Client(cluster) as client:
                spec, rows = sweep(spec, client, on_result=progress, histories=a.histories)
        else:
            with Client(a.scheduler) as client:
                spec, rows = sweep(spec, client, on_result=progress, histories=a.histories)
    except SpecError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    text = table_csv(spec, rows)
    if a.out:
        with open(a.out, "w", encoding="utf-8", newline="") as f:
            f.write(text)
        failed = sum(1 for r in rows if r[3])
        print(f"{len(rows)} runs, {failed} failed: {a.out}", file=sys.stderr)
    else:
        sys.stdout.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
