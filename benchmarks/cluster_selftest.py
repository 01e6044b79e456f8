"""`planc selftest` here (--jobs 2) and on a dask LocalCluster of two workers, side by
side: the same counts either way, and the time each took.

    python benchmarks/cluster_selftest.py [COUNT] > benchmarks/records/cluster-selftest.txt
"""

from __future__ import annotations

import sys
import tempfile
import time

from _common import ROOT  # noqa: F401 - puts this checkout first on sys.path

from smtlib_planner.experiments.selftest import selftest


def main() -> None:
    from distributed import LocalCluster

    count = int(sys.argv[1]) if len(sys.argv) > 1 else 2000
    print(
        f"# python benchmarks/cluster_selftest.py {count}: seed 0, every installed SMT solver, both encodings"
    )
    with tempfile.TemporaryDirectory() as out:
        t0 = time.perf_counter()
        local, _ = selftest(count, out, seed=0, progress=False, jobs=2)
        print(f"--jobs 2:              {time.perf_counter() - t0:6.1f} s  {dict(sorted(local.items()))}")
        with LocalCluster(
            n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
        ) as cluster:
            t0 = time.perf_counter()
            remote, _ = selftest(count, out, seed=0, progress=False, scheduler=cluster.scheduler_address)
            print(
                f"LocalCluster, 2 workers: {time.perf_counter() - t0:6.1f} s  {dict(sorted(remote.items()))}"
            )
    print("same counts" if local == remote else "COUNTS DIFFER")


if __name__ == "__main__":
    main()
