"""Runs a SPEC with wheelroad_dask on a LocalCluster of 2 worker processes and
kills (SIGKILL) one worker process after the third finished run; writes the
table to OUT and prints a JSON line with what happened.

usage: dask_kill.py SPEC OUT
"""

import json
import os
import signal
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "python"))

from dask.distributed import Client, LocalCluster  # noqa: E402

import wheelroad_dask  # noqa: E402


def main():
    spec_path, out = sys.argv[1], sys.argv[2]
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            Client(cluster) as client:
        spec, rows, killed, after = run(client, spec_path)
    with open(out, "w", encoding="utf-8", newline="") as f:
        f.write(wheelroad_dask.table_csv(spec, rows))
    print(json.dumps({"killed": killed["pid"], "at": killed["at"], "runs": len(rows),
                      "workers_after": sorted(after.values())}))


def run(client, spec_path):
    pids = client.run(os.getpid)
    victim = sorted(pids.values())[0]
    killed = {"pid": None, "at": None}

    def on_result(done, total):
        if done == 3 and killed["pid"] is None:
            os.kill(victim, signal.SIGKILL)
            killed["pid"], killed["at"] = victim, done

    spec, rows = wheelroad_dask.sweep(spec_path, client, on_result=on_result)
    after = client.run(os.getpid)
    return spec, rows, killed, after


if __name__ == "__main__":
    main()
