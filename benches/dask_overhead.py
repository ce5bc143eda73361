"""The Dask LocalCluster overhead per run of wheelroad_dask (docs/benchmarks.md).

usage: dask_overhead.py FMU [RUNS] [STOP]

The SPEC: Tatra815 on a class C road, a grid of RUNS body masses, STOP seconds at a
2 ms communication step. Measured (time.perf_counter, wall clock):
 (a) the runs one after the other in this process (wheelroad_dask.run_case, fmpy);
 (b) the same runs through a LocalCluster of 2 worker processes (1 thread each),
     cluster start-up timed apart;
 overhead per run = (b)·2/RUNS − (a)/RUNS: the worker-seconds a run costs beyond
 the run itself (scheduling, serialization, result transfer).
"""

import json
import os
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "python"))

import wheelroad_dask  # noqa: E402


def main():
    fmu = os.path.abspath(sys.argv[1])
    runs = int(sys.argv[2]) if len(sys.argv) > 2 else 64
    stop = float(sys.argv[3]) if len(sys.argv) > 3 else 0.2
    spec_text = json.dumps({
        "fmu": fmu, "stop": stop, "step": 0.002,
        "parameters": {"road.source": "iso8608", "road.iso.class": "C", "vehicle.speed": 10.0},
        "grid": {"body.mass": [10000.0 + 50.0 * k for k in range(runs)]},
        "outputs": ["tyre.frontRight.Fz", "body.z"],
        "statistics": ["min", "max", "mean", "rms", "std", "dlc", "p95", "final"],
    })
    spec = wheelroad_dask.parse_spec(spec_text)
    with open(fmu, "rb") as f:
        data = f.read()
    cases = spec.expand()
    fields = lambda v: (spec.start, spec.stop, spec.step, spec.from_, tuple(spec.outputs),  # noqa: E731
                        tuple(spec.statistics), tuple(spec.assignments(v)))
    wheelroad_dask.run_case(data, fields(cases[0][1]), 0, cases[0][1])  # unpack once, warm
    t0 = time.perf_counter()
    for i, v in cases:
        r = wheelroad_dask.run_case(data, fields(v), i, v)
        assert r[2] == "", r
    seq = time.perf_counter() - t0

    from dask.distributed import Client, LocalCluster

    t0 = time.perf_counter()
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            Client(cluster) as client:
        startup = time.perf_counter() - t0
        wheelroad_dask.sweep(spec, client)  # warm: the FMU unpacked on both workers
        t0 = time.perf_counter()
        _, rows = wheelroad_dask.sweep(spec, client)
        dask = time.perf_counter() - t0
    assert all(not r[3] for r in rows)
    print(json.dumps({
        "runs": runs, "stop_s": stop, "steps_per_run": round(stop / 0.002),
        "sequential_per_run_ms": 1e3 * seq / runs,
        "dask_wall_per_run_ms": 1e3 * dask / runs,
        "dask_overhead_per_run_ms": 1e3 * (2 * dask - seq) / runs,
        "cluster_startup_s": startup,
    }, indent=1))


if __name__ == "__main__":
    main()
