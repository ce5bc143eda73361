"""Simulated seconds per wall second of each shipped SSP system in the three masters, side by
side in one run (docs/benchmarks.md, "Shipped systems in three masters").

usage: ssp_masters.py WHEELROAD FMU_DIR [STOP]

WHEELROAD is the wheelroad executable, FMU_DIR the output folder of `wheelroad fmu` (it holds
powertrain_mis2.ssp and tatra_road.ssp). Each system runs STOP seconds (default: 10) at its own
1 ms step, Jacobi, in
 (a) `wheelroad cosim SYSTEM --stop STOP --output FILE` (wall clock of the whole process:
     unpacking, loading, stepping, writing the CSV of every connector);
 (b) fmpy's `simulate_ssp(SYSTEM, stop_time=STOP, step_size=0.001, parameter_set=...)` (the
     SSD's bindings passed; its loop records every connector; extraction and loading included);
 (c) libcosimpy `CosimExecution.from_ssp_file(SYSTEM, step_size=1 ms)` and `simulate_until`
     (loading included; a last-value observer only).
Timed with time.perf_counter; each master runs each system once after one warm-up run of 1 s.
"""

import json
import os
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "tests", "python"))

from fmpy_tool import bound_parameter_set  # noqa: E402


def ours(exe, ssp, stop, out):
    t0 = time.perf_counter()
    subprocess.run([exe, "cosim", ssp, "--stop", str(stop), "--output", out], check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - t0


def fmpy_run(ssp, stop):
    from fmpy.ssp.simulation import simulate_ssp
    t0 = time.perf_counter()
    simulate_ssp(ssp, stop_time=stop, step_size=1e-3, parameter_set=bound_parameter_set(ssp))
    return time.perf_counter() - t0


def libcosim_run(ssp, stop):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    log_output_level(CosimLogLevel.ERROR)
    t0 = time.perf_counter()
    e = CosimExecution.from_ssp_file(ssp_path=ssp, step_size=1_000_000)
    e.add_observer(observer=CosimObserver.create_last_value())
    if not e.simulate_until(target_time=int(round(stop * 1e9))):
        raise SystemExit("libcosim failed on %s" % ssp)
    wall = time.perf_counter() - t0
    del e
    return wall


def main():
    exe, fmu_dir = sys.argv[1], sys.argv[2]
    stop = float(sys.argv[3]) if len(sys.argv) > 3 else 10.0
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "out.csv")
        for name in ["powertrain_mis2.ssp", "tatra_road.ssp"]:
            ssp = os.path.join(fmu_dir, name)
            ours(exe, ssp, 1.0, out), fmpy_run(ssp, 1.0), libcosim_run(ssp, 1.0)
            walls = {"wheelroad cosim": ours(exe, ssp, stop, out), "fmpy simulate_ssp": fmpy_run(ssp, stop),
                     "libcosimpy": libcosim_run(ssp, stop)}
            for master, wall in walls.items():
                rows.append({"system": name, "master": master, "stop_s": stop, "wall_s": wall,
                             "simulated_s_per_wall_s": stop / wall})
    print("| system | master | wall [s] | simulated s per wall s |")
    print("|---|---|---|---|")
    for r in rows:
        print("| %s | %s | %.2f | %.1f |" % (r["system"], r["master"], r["wall_s"], r["simulated_s_per_wall_s"]))
    print(json.dumps(rows))


if __name__ == "__main__":
    main()
